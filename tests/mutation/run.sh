#!/usr/bin/env bash
# Mutation run: applies each one-line mutant of tests/mutation/mutants.txt to a copy of the tree and
# reports whether the test suite caught it.  For each mutant it rebuilds the test program named in the
# mutant's sixth field (test_soundness if none) and runs first the test cases named after it
# (PROGRAM:CASE[:CASE...], Boost.Test's --run_test list), then the whole program, and only if those
# pass it rebuilds everything and runs the rest of the suite (ctest, stopping at the first failure);
# a mutant caught there counts only if the failing test passes on the unmutated tree, run again after
# the file is restored (the baseline below runs the named programs only).  The sixth field may also
# name a test of ctest that is not a program (mpi_plane), for which everything is built.
# Tests of the foundation's headers link that layer alone (tests/CMakeLists.txt), so a mutant there
# rebuilds its test program only.  Every mutant must be caught, except those marked equivalent (with
# the reason) in mutants.txt, which run their own test only; the exit code is 1 if one survived (or
# could not be applied, or does not compile: such a mutant tests nothing and must be rewritten), 0
# otherwise.
# The mutants are shared among --shards copies of the tree (default 2), each with its own build, that
# take the next mutant of the list when they are free: most mutants recompile one file and run one
# program, so two of them keep two cores busy.  The copies compile through one ccache (Debian package
# ccache; used only here), in $DISKCERT_MUTATION_CCACHE (default ~/.cache/diskcert-mutation): the
# second copy's build and every restored file are cache hits, and so is a mutant met in an earlier run.
# data/benchmarks/mutation.md has the times.  Run on demand,
#   bash tests/mutation/run.sh [--out FILE] [--only ID[,ID...]] [--shards N] [--jobs N] [--targeted-only]
# --jobs: build jobs of each copy (default: cores / shards, at least 1).  --targeted-only runs each
# mutant's own test and nothing else (a mutant it does not catch is reported "SURVIVED its test", to be
# given a test that catches it or rerun without the option).
# The working tree is never modified (the copies live in a temporary directory).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
out="" only="" shards=2 jobs="" targeted_only=""
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    --only) only=",$2,"; shift 2 ;;
    --shards) shards=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --targeted-only) targeted_only=1; shift ;;
    -h|--help) sed -n '2,25p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[[ "$shards" =~ ^[1-8]$ ]] || { echo "run.sh: --shards is 1..8" >&2; exit 2; }
[ -n "$jobs" ] || jobs=$(( $(nproc) / shards > 0 ? $(nproc) / shards : 1 ))
[[ "$jobs" =~ ^[1-9][0-9]?$ ]] || { echo "run.sh: --jobs is 1..99" >&2; exit 2; }
run_start=$(date +%s)
# the tree the copies are made of (before anything is written, --out included)
tree="commit $(cd "$top" && git rev-parse --short=12 HEAD)$(cd "$top" && git diff --quiet HEAD -- || echo " with uncommitted changes")"
work=$(mktemp -d /tmp/diskcert-mutation.XXXXXX)
chmod 755 "$work"  # test_output runs the copy's programs as the user nobody (a read-only folder)
trap 'jobs -p | xargs -r kill 2>/dev/null; rm -rf "$work"' EXIT
echo "mutation run in $work ($shards copies, each building with -j$jobs)"
launcher=()
if command -v ccache > /dev/null; then
  export CCACHE_DIR="${DISKCERT_MUTATION_CCACHE:-$HOME/.cache/diskcert-mutation}" CCACHE_BASEDIR="$work" CCACHE_NOHASHDIR=1
  mkdir -p "$CCACHE_DIR"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
else
  echo "ccache not found: every restored file is compiled again (install the Debian package ccache to halve the run)"
fi

# One copy of the tree, configured and built.  -O1: the same code and tests (the rigour does not rest on
# the optimiser: -frounding-math and the interval types' rounding barriers are kept), compiled in about
# half the time of -O3.
make_copy() {
  local w=$work/s$1
  mkdir -p "$w"
  (cd "$top" && git ls-files -z | xargs -0 -I{} cp --parents {} "$w/")
  cmake -S "$w" -B "$w/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" "${launcher[@]}" > "$w/configure.log"
  cmake --build "$w/build" -j"$(nproc)" > "$w/build.log" 2>&1 || { echo "the unmutated tree does not build ($w/build.log)" >&2; exit 1; }
}
for ((k = 0; k < shards; ++k)); do make_copy "$k"; done
# a mutant is caught only if its test fails where the unmutated tree's passes: the targeted tests first
targets=$(awk -F' [|] ' '!/^#/ && NF > 4 { t = (NF > 5 && $6 != "") ? $6 : "test_soundness"; gsub(/ /, "", t); sub(/:.*/, "", t); print t }' "$work/s0/tests/mutation/mutants.txt" | sort -u | paste -sd'|')
(cd "$work/s0/build" && ctest -j"$(nproc)" -R "^($targets)\$" > "$work/baseline.log" 2>&1) || { echo "the unmutated tree fails a targeted test ($work/baseline.log):" >&2; grep -E "Failed|\*\*\*" "$work/baseline.log" >&2; exit 1; }
echo "unmutated tree: the targeted tests ($targets) pass"

# the mutants to run, one a line (the copy's list: editing the list during a run changes nothing)
grep -v -e '^#' -e '^$' "$work/s0/tests/mutation/mutants.txt" | while IFS= read -r line; do
  id=$(printf '%s' "$line" | sed 's/ | .*//' | xargs)
  [ -n "$only" ] && [[ "$only" != *",$id,"* ]] && continue
  printf '%s\n' "$line"
done > "$work/list"
total=$(wc -l < "$work/list")
echo 0 > "$work/next"

# The next mutant's number (1-based) for a free copy, or nothing when none is left.
next_mutant() {
  (
    flock 9
    local i
    i=$(( $(cat "$work/next") + 1 ))
    echo "$i" > "$work/next"
    [ "$i" -le "$total" ] && echo "$i"
  ) 9> "$work/next.lock"
}

# Mutant number $2 in copy $1: its table row to $work/row.N, its class (caught, equivalent, failed) to
# $work/class.N.
run_mutant() {
  local w=$work/s$1 i=$2 line id file from to what test equiv target n start result class first named targeted cases secs
  line=$(sed -n "${i}p" "$work/list")
  # fields separated by ' | '; '\|' inside a field stands for a literal '|'
  IFS=$'\x1f' read -r id file from to what test equiv < <(printf '%s' "$line" | sed 's/\\|/\x1e/g; s/ | /\x1f/g' | tr -d '\n') || true
  from=${from//$'\x1e'/|}; to=${to//$'\x1e'/|}
  what=${what//$'\x1e'/|}; what=${what//|/\\|}; equiv=${equiv:-}; equiv=${equiv//$'\x1e'/|}; equiv=${equiv//|/\\|}  # every '|' escaped for the Markdown table
  id=$(echo "$id" | xargs); file=$(echo "$file" | xargs); test=$(echo "${test:-}" | xargs)
  target="$w/$file"
  n=$(FROM="$from" perl -0ne '$c = () = /\Q$ENV{FROM}\E/g; print $c' "$target")
  if [ "$n" != "1" ]; then
    echo "[$id] the text occurs $n times in $file: not applied"
    echo "| $id | $what | NOT APPLIED ($n matches) | | |" > "$work/row.$i"
    echo failed > "$work/class.$i"
    return
  fi
  cp "$target" "$w/original"
  FROM="$from" TO="$to" perl -0pi -e 's/\Q$ENV{FROM}\E/$ENV{TO}/' "$target"
  start=$(date +%s)
  : > "$w/mutant-test.log"  # this mutant's output only: the first failing test is read from it
  result="caught" class=caught first=""  # class: caught, equivalent or failed (the counts); result: the words shown
  # the mutant's own test cases first, then its whole program (that program alone is rebuilt), then everything else
  named=${test:-test_soundness}
  targeted=${named%%:*} cases=""
  [[ "$named" == *:* ]] && cases=${named#*:}
  # a test of ctest that is not a program of its own (mpi_plane: a script) builds everything
  local build_target=(--target "$targeted")
  [ -x "$w/build/tests/$targeted" ] || build_target=()
  if ! cmake --build "$w/build" -j"$jobs" "${build_target[@]}" > "$w/mutant-build.log" 2>&1; then
    result="DOES NOT COMPILE" class=failed
  elif [ -n "$cases" ] && ! (cd "$w/build/tests" && timeout 900 "./$targeted" --run_test="$cases" > "$w/mutant-test.log" 2>&1); then
    first=$named
  elif ! (cd "$w/build" && ctest -R "^$targeted\$" --timeout 900 >> "$w/mutant-test.log" 2>&1); then
    first=$targeted
  elif [ -n "$equiv" ]; then
    result="$equiv (survives its test)" class=equivalent
  elif [ -n "$targeted_only" ]; then
    result="SURVIVED its test" class=failed
  elif ! cmake --build "$w/build" -j"$jobs" > "$w/mutant-build.log" 2>&1; then
    result="DOES NOT COMPILE" class=failed
  elif ! (cd "$w/build" && ctest -j"$jobs" -E "^$targeted\$" --stop-on-failure --timeout 900 >> "$w/mutant-test.log" 2>&1); then
    first=$(grep -m1 -E '\*\*\*Failed|Failed  |Exception|Not Run|Timeout' "$w/mutant-test.log" | sed -E 's/.*Test +#[0-9]+: ([^ ]+).*/\1/' || true)
    # the failing test may be one the baseline did not run: it counts only if it passes on the unmutated tree
    cp "$w/original" "$target"
    touch "$target"
    if [ -z "$first" ]; then
      result="NOT CAUGHT: the suite failed, but no failing test is named in its log" class=failed
    elif ! cmake --build "$w/build" -j"$jobs" > "$w/mutant-build.log" 2>&1 || ! (cd "$w/build" && ctest -R "^$first\$" --timeout 900 > "$w/unmutated-test.log" 2>&1); then
      result="NOT CAUGHT: $first fails on the unmutated tree too" class=failed
    fi
    first="the whole suite: $first"
  else
    result="SURVIVED" class=failed
  fi
  secs=$(( $(date +%s) - start ))
  echo "[$id] $result ($secs s) $first"
  echo "| $id | $what | $result | $first | $secs |" > "$work/row.$i"
  echo "$class" > "$work/class.$i"
  if [ "$class" = caught ] && [ -n "$equiv" ]; then echo "[$id] caught although listed as equivalent: revisit its explanation"; fi
  cp "$w/original" "$target"
  touch "$target"
}

# each copy takes the next mutant until none is left
for ((k = 0; k < shards; ++k)); do
  ( while i=$(next_mutant) && [ -n "$i" ]; do run_mutant "$k" "$i"; done ) &
done
wait
count() { cat "$work"/class.* 2> /dev/null | grep -cx "$1" || true; }
caught=$(count caught) equivalent=$(count equivalent) survived=$(count failed)
missing=$(( total - caught - equivalent - survived ))
survived=$(( survived + missing ))  # a mutant without a result (a copy that stopped) counts as failed
summary="$caught of $total mutants caught, $equivalent equivalent (explained in mutants.txt), $survived survived or not applied"
echo "$summary"
if [ -n "$out" ]; then
  elapsed=$(( $(date +%s) - run_start ))
  {
    echo "# Mutation run (\`bash tests/mutation/run.sh --out data/benchmarks/mutation.md\`)"
    echo
    echo "Written by tests/mutation/run.sh: $(date -u +%Y-%m-%dT%H:%M:%SZ), $tree, $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)),"
    echo "$shards copies of the tree, each building with -j$jobs; $summary; the whole run $elapsed s ($(( elapsed / 60 )) min) with the copies' builds and the unmutated baseline."
    echo "Each mutant's line of tests/mutation/mutants.txt names what it removes and the test expected to catch it; a mutant that"
    echo "no test can catch is marked equivalent there, with the reason, and shown so below.  The seconds are the mutant's own"
    echo "rebuild and tests, while the other copy ran another mutant."
    echo
    echo "| mutant | what it removes | result | first failing test | seconds |"
    echo "|---|---|---|---|---|"
    for ((i = 1; i <= total; ++i)); do
      if [ -f "$work/row.$i" ]; then cat "$work/row.$i"; else echo "| $(sed -n "${i}p" "$work/list" | sed 's/ | .*//') | | NO RESULT | | |"; fi
    done
  } > "$out"
fi
[ "$survived" -eq 0 ]
