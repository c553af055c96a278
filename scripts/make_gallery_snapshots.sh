#!/bin/sh
# make_gallery_snapshots.sh [RICCI_FLOW_PROGRAM]: the PNG snapshots of the gallery's figures in
# doc/Ricci_flow/fig/ (the manual's and the README's pictures). They are the screenshots of the
# browser test (test/Ricci_flow/browser/gallery_test.mjs, ctest -L browser), taken from the page of
# `ricci_flow gallery --quick` after its checks: the pictures of the manual are the ones the test
# checks. Needs node, npm ci (playwright-core, three) and /usr/bin/chromium.
set -e
root=$(cd "$(dirname "$0")/.." && pwd)
program=${1:-$root/build/bin/ricci_flow}
exec node "$root/test/Ricci_flow/browser/gallery_test.mjs" --program "$program" --source "$root" --snapshots "$root/doc/Ricci_flow/fig"
