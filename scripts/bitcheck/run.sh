#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
#
# scripts/bitcheck/run.sh BASE_BUILD NEW_BUILD OUT [--quick | --no-bench]
#
# The bit-check of a refactoring step: runs the same computations with the programs of two builds
# (each a CMake build dir with -DRICCI_FLOW_BUILD_BENCHMARKS=ON and the targets
# disk_corpus_benchmark, ricci_flow and record_gradient_flow) and compares what they wrote with
# scripts/bitcheck/compare.py (exact: every counter and every bit of every float). Run it from the
# repository root; the corpus is ../shared/meshes/disk. It writes OUT/base and OUT/new and prints
# the comparison; the exit code is compare.py's.
#
#  - disk_corpus_benchmark --dump on every corpus disk, with 1 and 2 TBB threads (the manual's
#    promise: the same bits whatever the number of threads), for the five Ricci_flow methods of
#    the benchmark and the bit-check's: the four circle packings and the gradient flow (free
#    boundary), binary128 (the Riemann map of nefertiti and mushroom);
#  - ricci_flow disk on every corpus disk with --boundary free, circle, polygon and mixed (side
#    files from boundary_files.py), --flips on and off, --boundary-flips on with --subdivision
#    (the OBJs byte for byte, REPORT.json without its seconds_* keys);
#  - ricci_flow cap and deform on bff_hemisphere and mushroom;
#  - record_gradient_flow (its CSV).
# --quick: the benchmark dumps with 1 thread and the disk runs on nefertiti, mushroom and
# lion-head only (for a step that a full run has covered and whose change is small).
# --no-bench: everything but the benchmark dumps (compared on their own, for instance while the
# benchmark of one build runs elsewhere).
set -u
if [ $# -lt 3 ]; then sed -n 3,24p "$0"; exit 2; fi
BASE=$1; NEW=$2; OUT=$3; QUICK=${4:-}
HERE=$(cd "$(dirname "$0")" && pwd)
CORPUS=../shared/meshes/disk
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
SIDE=$OUT/side
mkdir -p "$SIDE"

DISKS=$(ls "$CORPUS" | sort)
SMALL="cgal_nefertiti.off cgal_mushroom.off cgal_lion-head.off"
[ "$QUICK" = "--quick" ] && DISKS=$SMALL
for d in $DISKS; do python3 "$HERE/boundary_files.py" "$CORPUS/$d" "$SIDE/$d.corners" "$SIDE/$d.scale"; done

METHODS=ricci_flow_circle,ricci_flow_free,ricci_flow_circle_double,ricci_flow_circle_flips,ricci_flow_free_flips,ricci_flow_thurston_free,ricci_flow_tangential_free,ricci_flow_inversive_free,ricci_flow_virtual_free,ricci_flow_gradient_free,ricci_flow_circle_quad

run_build() {
  local B=$1 D=$2
  rm -rf "$D"; mkdir -p "$D"
  local threads="1 2"
  [ "$QUICK" = "--quick" ] && threads=1
  [ "$QUICK" = "--no-bench" ] && threads=
  for t in $threads; do
    mkdir -p "$D/bench_t$t"
    local files=""
    for d in $DISKS; do files="$files $CORPUS/$d"; done
    "$B/bin/disk_corpus_benchmark" $files --methods $METHODS --dump "$D/bench_t$t" --threads $t \
      -o "$OUT/csv_$(basename "$D")_t$t.csv" > /dev/null 2> "$OUT/log_$(basename "$D")_bench_t$t.txt"
  done
  for d in $DISKS; do
    local stem=${d%%.*}
    for mode in free circle polygon mixed; do
      local extra=""
      [ $mode = polygon ] && extra="--corners $SIDE/$d.corners"
      [ $mode = mixed ] && extra="--scale $SIDE/$d.scale"
      for flips in on off; do
        local o="$D/disk/$stem.$mode.flips_$flips"
        mkdir -p "$o"
        "$B/bin/ricci_flow" disk "$CORPUS/$d" --boundary $mode $extra --flips $flips -o "$o/map.obj" --report "$o/REPORT.json" \
          --quiet > "$o/stdout.txt" 2> /dev/null
        echo "exit $?" >> "$o/stdout.txt"
      done
    done
    local o="$D/disk/$stem.circle.boundary_flips"
    mkdir -p "$o"
    "$B/bin/ricci_flow" disk "$CORPUS/$d" --boundary circle --flips on --boundary-flips on --subdivision -o "$o/map.obj" \
      --report "$o/REPORT.json" --quiet > "$o/stdout.txt" 2> /dev/null
    echo "exit $?" >> "$o/stdout.txt"
  done
  for d in bff_hemisphere.obj cgal_mushroom.off; do
    local stem=${d%%.*}
    mkdir -p "$D/cap/$stem" "$D/deform"
    "$B/bin/ricci_flow" cap "$CORPUS/$d" -o "$D/cap/$stem/cap.obj" --report "$D/cap/$stem/REPORT.json" --quiet \
      > "$D/cap/$stem/stdout.txt" 2> /dev/null
    echo "exit $?" >> "$D/cap/$stem/stdout.txt"
    "$B/bin/ricci_flow" deform "$CORPUS/$d" -o "$D/deform/$stem" --quiet > "$D/deform/$stem.stdout.txt" 2> /dev/null
    echo "exit $?" >> "$D/deform/$stem.stdout.txt"
  done
  mkdir -p "$D/record_gradient_flow"
  (cd "$D/record_gradient_flow" && "$B/bin/record_gradient_flow" "$OLDPWD/$CORPUS/cgal_mushroom.off" > stdout.txt 2>&1;
   echo "exit $?" >> stdout.txt; sed -i '/seconds\|[0-9] s$/d' stdout.txt)
}

echo "base: $BASE"; run_build "$BASE" "$OUT/base"
echo "new:  $NEW";  run_build "$NEW" "$OUT/new"
python3 "$HERE/compare.py" "$OUT/base" "$OUT/new" > "$OUT/compare.txt"
rc=$?
grep -v ': identical$' "$OUT/compare.txt"
exit $rc
