#!/usr/bin/env bash
# Quick start: install what is missing, configure into build/, build the main program, and run it
# on the bundled default mesh. Prints where the results are.
set -euo pipefail
cd "$(dirname "$0")"
scripts/install_dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target ricci_flow
mkdir -p build/quickstart
build/bin/ricci_flow disk examples/Ricci_flow/data/nefertiti.off \
  -o build/quickstart/nefertiti.obj --report build/quickstart/nefertiti_report.json
echo "results: $(pwd)/build/quickstart/nefertiti.obj (textured OBJ) and $(pwd)/build/quickstart/nefertiti_report.json"
