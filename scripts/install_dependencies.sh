#!/usr/bin/env bash
# Installs the Debian packages Ricci_flow needs, only those that are missing.
#   scripts/install_dependencies.sh          build and test
#   scripts/install_dependencies.sh --ci     also clang and its sanitizer/libFuzzer runtimes
set -euo pipefail
# build: the compiler, CMake, CGAL and its dependencies, zlib (.gz meshes), CHOLMOD, TBB, CLI11 (the
# command line), nlohmann-json (the reports); tests: Python 3 with jsonschema (the reports against
# their schemas), GNU parallel (the sharded batch run)
PKGS="g++ make cmake libcgal-dev libeigen3-dev libboost-dev libgmp-dev libmpfr-dev zlib1g-dev libsuitesparse-dev libtbb-dev libcli11-dev nlohmann-json3-dev python3 python3-jsonschema parallel"
if [ "${1:-}" = "--ci" ]; then PKGS="$PKGS clang libclang-rt-14-dev"; fi
missing=""
for p in $PKGS; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -z "$missing" ]; then
  echo "ricci_flow: all dependencies present"
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "ricci_flow: installing$missing"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq $missing
