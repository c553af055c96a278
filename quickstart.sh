#!/usr/bin/env bash
# Quick start: install what is missing, configure into build/, build the main program, and run it
# on the bundled default mesh. Prints where the results are.
set -euo pipefail
cd "$(dirname "$0")"
scripts/install_dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target ricci_flow
mkdir -p build/quickstart
# the map as an OBJ with its checkerboard texture (nefertiti.mtl, nefertiti_checker.png: any OBJ
# viewer shows the squares on the surface, square where the map is conformal), the layout as an
# SVG drawing, and the report
build/bin/ricci_flow disk examples/Ricci_flow/data/nefertiti.off \
  -o build/quickstart/nefertiti.obj --report build/quickstart/nefertiti_report.json \
  --texture checker --svg build/quickstart/nefertiti_layout.svg
q="$(pwd)/build/quickstart"
echo "results: $q/nefertiti.obj (textured OBJ) and $q/nefertiti_report.json"
echo "pictures: $q/nefertiti_checker.png (the checkerboard texture, named by $q/nefertiti.mtl) and $q/nefertiti_layout.svg (the flat layout)"
