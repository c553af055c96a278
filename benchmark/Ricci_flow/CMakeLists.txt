# Benchmarks (not part of ctest): corpus runs with peers measured in the same run, and the
# generator of the reproducible large cases. See README.md.
add_executable(disk_corpus_benchmark disk_corpus_benchmark.cpp)
find_package(CLI11 REQUIRED CONFIG)
target_link_libraries(disk_corpus_benchmark PRIVATE Ricci_flow_programs CLI11::CLI11)

add_executable(make_disk_1m make_disk_1m.cpp)
target_link_libraries(make_disk_1m PRIVATE Ricci_flow_programs CLI11::CLI11)

add_executable(closed_corpus_benchmark closed_corpus_benchmark.cpp)
target_link_libraries(closed_corpus_benchmark PRIVATE Ricci_flow_programs CLI11::CLI11)
