#!/usr/bin/env bash
# Installs the Debian packages Ricci_flow needs, only those that are missing.
#   scripts/install_dependencies.sh          build and test
#   scripts/install_dependencies.sh --ci     also clang and its sanitizer/libFuzzer runtimes, and Chromium
#                                            (the gallery page's browser test)
set -euo pipefail
# build: the compiler, CMake, CGAL and its dependencies, zlib (.gz meshes), CHOLMOD, TBB, CLI11 (the
# command line), nlohmann-json (the reports); tests: Python 3 with jsonschema (the reports against
# their schemas), GNU parallel (the sharded batch run); libpng (the PNG textures and pictures); node and
# npm for the npm packages of package.json; pybind11, python3-dev and numpy for the Python module (python/) (three.js for the gallery's viewer, the Khronos glTF
# validator, playwright-core to drive Chromium), installed with `npm ci` below
PKGS="g++ make cmake libcgal-dev libeigen3-dev libboost-dev libgmp-dev libmpfr-dev zlib1g-dev libsuitesparse-dev libtbb-dev libcli11-dev nlohmann-json3-dev python3 python3-jsonschema parallel libpng-dev pybind11-dev python3-dev python3-numpy"
if [ "${1:-}" = "--ci" ]; then PKGS="$PKGS clang libclang-rt-14-dev chromium"; fi
# node and npm: Debian's, unless a node with its npm is already installed (another distribution of it)
if ! command -v npm >/dev/null 2>&1; then PKGS="$PKGS nodejs npm"; fi
missing=""
for p in $PKGS; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -z "$missing" ]; then
  echo "ricci_flow: all Debian dependencies present"
else
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  echo "ricci_flow: installing$missing"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq $missing
fi
# the npm packages, exactly as package-lock.json pins them (into node_modules/, beside package.json)
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
if [ -f "$ROOT/package-lock.json" ] && command -v npm >/dev/null 2>&1; then
  if [ -d "$ROOT/node_modules/three" ] && [ -d "$ROOT/node_modules/gltf-validator" ] && [ -d "$ROOT/node_modules/playwright-core" ] &&
     [ "$ROOT/node_modules/.package-lock.json" -nt "$ROOT/package-lock.json" ]; then
    echo "ricci_flow: npm packages present"
  else
    echo "ricci_flow: npm ci (three, gltf-validator, playwright-core)"
    (cd "$ROOT" && npm ci --no-audit --no-fund --loglevel=error)
  fi
fi
