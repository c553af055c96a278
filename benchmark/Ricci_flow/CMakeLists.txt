# Benchmarks (not part of ctest): corpus runs with peers measured in the same run.
add_executable(disk_corpus_benchmark disk_corpus_benchmark.cpp)
target_link_libraries(disk_corpus_benchmark PRIVATE Ricci_flow_programs)
