#!/usr/bin/env bash
# Copyright (c) 2026 Ricci_flow contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Mutation check of the test suite (not in CI: slow). Applies, one at a time, the single-line
# mutations of the mathematics listed in scripts/mutations.txt, rebuilds only the test programs
# listed for each one, runs them (--part all, with a time limit) and records which fail. A
# mutation is killed when at least one of its programs exits with 1, crashes or times out; it
# survives when they all exit with 0 or 77. The file is restored after every mutation, also on
# Ctrl-C or an error (trap), from a copy saved before it was touched.
#
#   scripts/mutation_check.sh [--build DIR] [--only NAME]... [--jobs N] [--timeout S] [--list]
#
#   --build DIR   build directory, reused across mutations so that only the programs that include
#                 the mutated header recompile (default: build-mutation under the repository;
#                 configured here as Release without the examples if it has no CMakeCache.txt)
#   --only NAME   run this mutation only (repeatable); the baseline covers their programs only
#   --jobs N      test programs compiled at the same time (default 2; one translation unit each)
#   --timeout S   time limit of one test program run (default: 4 times its baseline run, at
#                 least 120 s)
#   --list        print the mutations (name, file:line, programs) and check their matches; no build
#
# Before the mutations, the baseline: every program listed by a selected mutation is built and
# run unmutated, and must pass (exit 0, or 77 if the corpus is absent), otherwise the script
# stops. At the end a markdown table `mutation | file:line | killed by` (the failing programs, or
# SURVIVED) and the run time. Exit status: 0 if every mutation was killed, 1 if one survived,
# 2 on a usage error, a missing or ambiguous match, a failed baseline or a mutant that does not
# compile (which tests nothing). Logs: DIR/mutation-logs/.
#
# scripts/mutations.txt: blocks of `key: value` lines separated by blank lines ('#' starts a
# comment line). Keys: name, file (relative to the repository), match (a fixed string that must
# occur exactly once in the file, within one line), replace (what it becomes), tests (the test
# programs that can see it, each optionally with a part: test_flips or test_flips:core), why (one
# line, printed by --list). The value starts after the first ': ' (leading spaces are kept for
# match and replace, so that indentation can be part of the match).

set -u

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
MUTATIONS="$ROOT/scripts/mutations.txt"
BUILD="$ROOT/build-mutation"
JOBS=2
TIMEOUT=""
LIST=0
ONLY=()

usage() { sed -n '12,22p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

while [ $# -gt 0 ]; do
  case "$1" in
    --build) BUILD="$2"; shift 2 ;;
    --only) ONLY+=("$2"); shift 2 ;;
    --jobs) JOBS="$2"; shift 2 ;;
    --timeout) TIMEOUT="$2"; shift 2 ;;
    --list) LIST=1; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "mutation_check: unknown option $1" >&2; usage >&2; exit 2 ;;
  esac
done
case "$JOBS" in ''|*[!0-9]*|0) echo "mutation_check: --jobs needs a positive integer" >&2; exit 2 ;; esac
if [ -n "$TIMEOUT" ]; then
  case "$TIMEOUT" in *[!0-9]*) echo "mutation_check: --timeout needs seconds (an integer)" >&2; exit 2 ;; esac
fi
case "$BUILD" in /*) ;; *) BUILD="$PWD/$BUILD" ;; esac

# ------------------------------------------------------------------------------------------
# the mutation table

M_NAME=(); M_FILE=(); M_MATCH=(); M_REPLACE=(); M_TESTS=(); M_WHY=()
parse_mutations()
{
  local line key value n=-1 have=0
  while IFS= read -r line || [ -n "$line" ]; do
    case "$line" in
      '#'*) continue ;;
      '') have=0; continue ;;
    esac
    key="${line%%:*}"
    value="${line#*: }"
    [ "$value" = "$line" ] && value=""
    if [ "$have" = 0 ]; then
      n=$((n + 1)); have=1
      M_NAME[n]=""; M_FILE[n]=""; M_MATCH[n]=""; M_REPLACE[n]=""; M_TESTS[n]=""; M_WHY[n]=""
    fi
    case "$key" in
      name) M_NAME[n]="$value" ;;
      file) M_FILE[n]="$value" ;;
      match) M_MATCH[n]="$value" ;;
      replace) M_REPLACE[n]="$value" ;;
      tests) M_TESTS[n]="$value" ;;
      why) M_WHY[n]="$value" ;;
      *) echo "mutation_check: $MUTATIONS: unknown key '$key'" >&2; exit 2 ;;
    esac
  done < "$MUTATIONS"
}

# occurrences of the fixed string $2 in the file $1 and the line of the first one: "COUNT LINE";
# a match that spans lines never occurs (awk reads line by line)
count_match()
{
  MATCH="$2" awk '
    BEGIN { m = ENVIRON["MATCH"]; n = 0; first = 0 }
    {
      s = $0
      while((p = index(s, m)) > 0) { n++; if(!first) first = NR; s = substr(s, p + length(m)) }
    }
    END { print n, first }' "$1"
}

# writes the file $1 with the single occurrence of $2 replaced by $3 to $4
apply_replacement()
{
  MATCH="$2" REPLACE="$3" awk '
    BEGIN { m = ENVIRON["MATCH"]; r = ENVIRON["REPLACE"] }
    {
      p = index($0, m)
      if(p > 0) print substr($0, 1, p - 1) r substr($0, p + length(m))
      else print
    }' "$1" > "$4"
}

parse_mutations
N=${#M_NAME[@]}
if [ "$N" -eq 0 ]; then echo "mutation_check: no mutation in $MUTATIONS" >&2; exit 2; fi

# the selection, and the check of every selected match
SEL=()
for ((i = 0; i < N; ++i)); do
  if [ ${#ONLY[@]} -gt 0 ]; then
    keep=0
    for o in "${ONLY[@]}"; do [ "$o" = "${M_NAME[i]}" ] && keep=1; done
    [ "$keep" = 1 ] || continue
  fi
  SEL+=("$i")
done
for o in "${ONLY[@]}"; do
  found=0
  for ((i = 0; i < N; ++i)); do [ "$o" = "${M_NAME[i]}" ] && found=1; done
  if [ "$found" = 0 ]; then echo "mutation_check: no mutation named '$o' (see --list)" >&2; exit 2; fi
done

M_LINE=()
bad=0
for i in "${SEL[@]}"; do
  f="$ROOT/${M_FILE[i]}"
  if [ -z "${M_NAME[i]}" ] || [ -z "${M_FILE[i]}" ] || [ -z "${M_MATCH[i]}" ] || [ -z "${M_TESTS[i]}" ]; then
    echo "mutation_check: mutation #$((i + 1)) '${M_NAME[i]}' lacks name, file, match or tests" >&2; bad=1; continue
  fi
  if [ ! -f "$f" ]; then echo "mutation_check: ${M_NAME[i]}: no file ${M_FILE[i]}" >&2; bad=1; continue; fi
  if [ "${M_MATCH[i]}" = "${M_REPLACE[i]}" ]; then echo "mutation_check: ${M_NAME[i]}: the replacement is the match" >&2; bad=1; continue; fi
  read -r cnt line <<< "$(count_match "$f" "${M_MATCH[i]}")"
  if [ "$cnt" != 1 ]; then
    echo "mutation_check: ${M_NAME[i]}: the match occurs $cnt times in ${M_FILE[i]} (must be exactly once; was the code moved?)" >&2
    echo "    match: ${M_MATCH[i]}" >&2
    bad=1; continue
  fi
  M_LINE[i]="$line"
done

if [ "$LIST" = 1 ]; then
  for i in "${SEL[@]}"; do
    printf '%-28s %s:%s\n    tests: %s\n    why:   %s\n' "${M_NAME[i]}" "${M_FILE[i]}" "${M_LINE[i]:-?}" "${M_TESTS[i]}" "${M_WHY[i]}"
  done
  exit $bad
fi
[ "$bad" = 0 ] || exit 2

# ------------------------------------------------------------------------------------------
# restoring the file of the current mutation, whatever happens

SAVE_DIR="$(mktemp -d "${TMPDIR:-/tmp}/mutation_check.XXXXXX")"
CURRENT_FILE=""
restore()
{
  if [ -n "$CURRENT_FILE" ]; then
    # a plain copy (new modification time), so that make rebuilds what saw the mutant
    cp "$SAVE_DIR/original" "$CURRENT_FILE" && echo "restored ${CURRENT_FILE#"$ROOT"/}"
    CURRENT_FILE=""
  fi
}
cleanup() { restore; rm -rf "$SAVE_DIR"; }
trap cleanup EXIT
trap 'echo "mutation_check: interrupted" >&2; exit 130' INT TERM HUP

# ------------------------------------------------------------------------------------------
# build and run

T0=$(date +%s)
BUILD_SECONDS=0
TEST_SECONDS=0
LOGS="$BUILD/mutation-logs"

if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  echo "== configuring $BUILD"
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DRICCI_FLOW_BUILD_EXAMPLES=OFF > /dev/null || exit 2
fi
mkdir -p "$LOGS"
GENERATOR="$(sed -n 's/^CMAKE_GENERATOR:INTERNAL=//p' "$BUILD/CMakeCache.txt")"

# the programs of a mutation's test list (without parts)
programs_of() { local t; for t in $1; do echo "${t%%:*}"; done; }

# builds the programs "$@" (log in $BUILD_LOG); false if one fails. The Makefile generator builds
# the goals of one `cmake --build` call one after the other, each a single translation unit, so
# up to --jobs calls run side by side; Ninja gets one call with -j.
build_programs()
{
  local t0 status=0 p pids=() names=()
  t0=$(date +%s)
  : > "$BUILD_LOG"
  if [ "$GENERATOR" = Ninja ]; then
    cmake --build "$BUILD" --target "$@" -j "$JOBS" >> "$BUILD_LOG" 2>&1 || status=1
  else
    for p in "$@"; do
      cmake --build "$BUILD" --target "$p" -j 1 > "$BUILD_LOG.$p" 2>&1 &
      pids+=($!); names+=("$p")
      if [ ${#pids[@]} -ge "$JOBS" ]; then
        wait "${pids[0]}" || status=1
        cat "$BUILD_LOG.${names[0]}" >> "$BUILD_LOG"; rm -f "$BUILD_LOG.${names[0]}"
        pids=("${pids[@]:1}"); names=("${names[@]:1}")
      fi
    done
    for k in "${!pids[@]}"; do
      wait "${pids[k]}" || status=1
      cat "$BUILD_LOG.${names[k]}" >> "$BUILD_LOG"; rm -f "$BUILD_LOG.${names[k]}"
    done
  fi
  BUILD_SECONDS=$((BUILD_SECONDS + $(date +%s) - t0))
  return $status
}

# the object file of program $1 depends on the file $2 (from the compiler's dependency file, when
# the generator keeps it): a mutation of a header that a listed program does not include would
# test nothing
program_sees_file()
{
  local d
  d="$(find "$BUILD" -path "*/CMakeFiles/$1.dir/*.o.d" 2>/dev/null | head -n 1)"
  [ -z "$d" ] && return 0
  grep -qF "$2" "$d"
}

declare -A BASE_SECONDS
# runs "PROGRAM[:PART]" $1 with the time limit $2; sets RUN_CODE, RUN_SECONDS, RUN_VERDICT (the
# text of the table: empty if it passed), log in $RUN_LOG
run_program()
{
  local spec="$1" limit="$2" prog part t0
  prog="${spec%%:*}"; part="all"
  [ "$spec" != "$prog" ] && part="${spec#*:}"
  t0=$(date +%s)
  ( cd "$ROOT" && exec timeout -k 10 "$limit" "$BUILD/bin/$prog" --part "$part" ) > "$RUN_LOG" 2>&1
  RUN_CODE=$?
  RUN_SECONDS=$(($(date +%s) - t0))
  TEST_SECONDS=$((TEST_SECONDS + RUN_SECONDS))
  # the failed checks: the closing line, or (timeout, crash) the FAILED lines printed before
  local failed checks
  failed="$(sed -n 's/^[0-9]* passed, \([0-9]*\) failed, [0-9]* skipped$/\1/p' "$RUN_LOG" | tail -n 1)"
  [ -z "$failed" ] && failed="$(grep -c '^FAILED ' "$RUN_LOG")"
  if [ "$failed" = 1 ]; then checks="1 failed check"; else checks="$failed failed checks"; fi
  case "$RUN_CODE" in
    0|77) RUN_VERDICT="" ;;
    1) RUN_VERDICT="$spec ($checks)" ;;
    124|137) RUN_VERDICT="$spec ($checks, then the time limit of $limit s)" ;;
    *) if [ "$RUN_CODE" -gt 128 ]; then RUN_VERDICT="$spec ($checks, then a crash: signal $((RUN_CODE - 128)))"
       else RUN_VERDICT="$spec ($checks, exit $RUN_CODE)"; fi ;;
  esac
}

# every program of the selection, once
ALL_SPECS=()
for i in "${SEL[@]}"; do
  for t in ${M_TESTS[i]}; do
    seen=0
    for s in "${ALL_SPECS[@]}"; do [ "$s" = "$t" ] && seen=1; done
    [ "$seen" = 1 ] || ALL_SPECS+=("$t")
  done
done
ALL_PROGRAMS=($(for s in "${ALL_SPECS[@]}"; do echo "${s%%:*}"; done | sort -u))

echo "== baseline: building ${ALL_PROGRAMS[*]} in $BUILD"
BUILD_LOG="$LOGS/baseline.build.log"
if ! build_programs "${ALL_PROGRAMS[@]}"; then
  echo "mutation_check: the unmutated programs do not build (see $BUILD_LOG)" >&2; exit 2
fi
for s in "${ALL_SPECS[@]}"; do
  RUN_LOG="$LOGS/baseline.${s/:/.}.log"
  run_program "$s" "${TIMEOUT:-7200}"
  BASE_SECONDS[$s]=$RUN_SECONDS
  printf '   %-32s exit %3d  %5d s\n' "$s" "$RUN_CODE" "$RUN_SECONDS"
  if [ -n "$RUN_VERDICT" ]; then
    echo "mutation_check: the baseline fails: $RUN_VERDICT (see $RUN_LOG); no mutation run" >&2; exit 2
  fi
  [ "$RUN_CODE" = 77 ] && echo "   (exit 77: $s skipped something, e.g. the corpus is absent: its coverage is partial)"
done

# ------------------------------------------------------------------------------------------
# the mutations

declare -A RESULT
SURVIVED=0
BROKEN=0
for i in "${SEL[@]}"; do
  name="${M_NAME[i]}"; file="$ROOT/${M_FILE[i]}"
  echo "== $name: ${M_FILE[i]}:${M_LINE[i]}"
  cp "$file" "$SAVE_DIR/original"
  CURRENT_FILE="$file"
  apply_replacement "$SAVE_DIR/original" "${M_MATCH[i]}" "${M_REPLACE[i]}" "$SAVE_DIR/mutant"
  cp "$SAVE_DIR/mutant" "$file"
  if cmp -s "$SAVE_DIR/original" "$file"; then
    restore; RESULT[$name]="NOT APPLIED"; BROKEN=1; continue
  fi
  progs=($(programs_of "${M_TESTS[i]}" | sort -u))
  BUILD_LOG="$LOGS/$name.build.log"
  if ! build_programs "${progs[@]}"; then
    echo "   the mutant does not compile (see $BUILD_LOG)"
    restore; RESULT[$name]="BUILD FAILED"; BROKEN=1; continue
  fi
  unseen=""
  for p in "${progs[@]}"; do program_sees_file "$p" "${M_FILE[i]}" || unseen="$unseen $p"; done
  if [ -n "$unseen" ]; then
    echo "   ${M_FILE[i]} is not included by$unseen"
    restore; RESULT[$name]="NOT INCLUDED by$unseen"; BROKEN=1; continue
  fi
  killers=""
  for t in ${M_TESTS[i]}; do
    RUN_LOG="$LOGS/$name.${t/:/.}.log"
    limit="$TIMEOUT"
    if [ -z "$limit" ]; then limit=$((4 * ${BASE_SECONDS[$t]})); [ "$limit" -lt 120 ] && limit=120; fi
    run_program "$t" "$limit"
    printf '   %-32s exit %3d  %5d s\n' "$t" "$RUN_CODE" "$RUN_SECONDS"
    [ -n "$RUN_VERDICT" ] && killers="${killers:+$killers, }$RUN_VERDICT"
  done
  restore
  if [ -z "$killers" ]; then RESULT[$name]="SURVIVED"; SURVIVED=1; else RESULT[$name]="$killers"; fi
  echo "   -> ${RESULT[$name]}"
done

# ------------------------------------------------------------------------------------------
# the table

TOTAL=$(($(date +%s) - T0))
COMMIT="$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo '?')"
DIRTY=""
git -C "$ROOT" diff --quiet HEAD -- 2>/dev/null || DIRTY=" (with uncommitted changes)"
echo
echo "Mutation check of $COMMIT$DIRTY, $(date -u +%Y-%m-%d), $JOBS build jobs"
echo
echo "| mutation | file:line | killed by |"
echo "| --- | --- | --- |"
for i in "${SEL[@]}"; do
  echo "| ${M_NAME[i]} | ${M_FILE[i]#include/CGAL/Ricci_flow/}:${M_LINE[i]} | ${RESULT[${M_NAME[i]}]:-not run} |"
done
echo
printf 'total %d s (%d:%02d:%02d): building %d s, running the tests %d s; logs in %s\n' \
  "$TOTAL" $((TOTAL / 3600)) $((TOTAL % 3600 / 60)) $((TOTAL % 60)) "$BUILD_SECONDS" "$TEST_SECONDS" "$LOGS"
echo "(the programs in $BUILD were last built from a mutant or against a restored header: the next build recompiles them)"
if [ "$BROKEN" = 1 ]; then exit 2; fi
if [ "$SURVIVED" = 1 ]; then exit 1; fi
exit 0
