#!/usr/bin/env bash
# Mutation run: applies each one-line mutant of tests/mutation/mutants.txt to a copy of the tree and
# reports whether the test suite caught it.  For each mutant it rebuilds the test program named in the
# mutant's last field (test_soundness if none) and runs first the test cases named after it
# (PROGRAM:CASE[:CASE...], Boost.Test's --run_test list), then the whole program, and only if those
# pass it rebuilds everything and runs the rest of the suite (ctest, stopping at the first failure).
# Tests of the foundation's headers link that layer alone (tests/CMakeLists.txt), so a mutant there
# rebuilds its test program only.  Every mutant must be caught, except those marked equivalent (with
# the reason) in mutants.txt, which run their own test only;
# the exit code is 1 if one survived (or could not be applied, or does not compile: such a mutant tests
# nothing and must be rewritten), 0 otherwise.  With ccache installed
# (Debian package ccache; used only here) the file restored after a mutant is a cache hit, so a mutant
# costs its own recompilation and its test (data/benchmarks/mutation.md has the times).  Run on demand,
#   bash tests/mutation/run.sh [--out FILE] [--only ID[,ID...]] [--jobs N] [--targeted-only]
# --targeted-only runs each mutant's own test and nothing else (a mutant it does not catch is reported
# "SURVIVED its test", to be given a test that catches it or rerun without the option).
# The working tree is never modified (the copy lives in a temporary directory).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
out="" only="" jobs=2 targeted_only=""
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    --only) only=",$2,"; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --targeted-only) targeted_only=1; shift ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
run_start=$(date +%s)
work=$(mktemp -d /tmp/diskcert-mutation.XXXXXX)
trap 'rm -rf "$work"' EXIT
(cd "$top" && git ls-files -z | xargs -0 -I{} cp --parents {} "$work/")
cp -r "$top/.git" "$work/.git" 2>/dev/null || true
echo "mutation run in $work"
launcher=()
if command -v ccache > /dev/null; then
  export CCACHE_DIR="$work/ccache" CCACHE_BASEDIR="$work" CCACHE_NOHASHDIR=1
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
else
  echo "ccache not found: every restored file is compiled again (install the Debian package ccache to halve the run)"
fi
# -O1: the same code and tests (the rigour does not rest on the optimiser: -frounding-math and the
# interval types' rounding barriers are kept), compiled in about half the time of -O3
cmake -S "$work" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" "${launcher[@]}" > "$work/configure.log"
cmake --build "$work/build" -j"$jobs" > "$work/build.log" 2>&1 || { echo "the unmutated tree does not build" >&2; exit 1; }
# a mutant is caught only if its test fails where the unmutated tree's passes: the targeted tests first
targets=$(awk -F' [|] ' '!/^#/ && NF > 4 { t = (NF > 5 && $6 != "") ? $6 : "test_soundness"; gsub(/ /, "", t); sub(/:.*/, "", t); print t }' "$work/tests/mutation/mutants.txt" | sort -u | paste -sd'|')
(cd "$work/build" && ctest -j"$jobs" -R "^($targets)\$" > "$work/baseline.log" 2>&1) || { echo "the unmutated tree fails a targeted test ($work/baseline.log):" >&2; grep -E "Failed|\*\*\*" "$work/baseline.log" >&2; exit 1; }
echo "unmutated tree: the targeted tests ($targets) pass"
report="| mutant | what it removes | result | first failing test | seconds |\n|---|---|---|---|---|\n"
caught=0 total=0 survived=0 equivalent=0
while IFS= read -r line; do
  case "$line" in ''|'#'*) continue ;; esac
  # fields separated by ' | '; '\|' inside a field stands for a literal '|'
  IFS=$'\x1f' read -r id file from to what test equiv < <(printf '%s' "$line" | sed 's/\\|/\x1e/g; s/ | /\x1f/g' | tr -d '\n') || true
  from=${from//$'\x1e'/|}; to=${to//$'\x1e'/|}
  what=${what//$'\x1e'/|}; what=${what//|/\\|}; equiv=${equiv:-}; equiv=${equiv//$'\x1e'/|}; equiv=${equiv//|/\\|}  # every '|' escaped for the Markdown table
  id=$(echo "$id" | xargs); file=$(echo "$file" | xargs); test=$(echo "${test:-}" | xargs)
  [ -n "$only" ] && [[ "$only" != *",$id,"* ]] && continue
  total=$((total + 1))
  target="$work/$file"
  cp "$target" "$work/original"
  n=$(FROM="$from" perl -0ne '$c = () = /\Q$ENV{FROM}\E/g; print $c' "$target")
  if [ "$n" != "1" ]; then
    echo "[$id] the text occurs $n times in $file: not applied"
    report+="| $id | $what | NOT APPLIED ($n matches) | | |\n"
    survived=$((survived + 1))
    continue
  fi
  FROM="$from" TO="$to" perl -0pi -e 's/\Q$ENV{FROM}\E/$ENV{TO}/' "$target"
  start=$(date +%s)
  : > "$work/mutant-test.log"  # this mutant's output only: the first failing test is read from it
  result="caught" first=""
  # the mutant's own test cases first, then its whole program (that program alone is rebuilt), then everything else
  named=${test:-test_soundness}
  targeted=${named%%:*} cases=""
  [[ "$named" == *:* ]] && cases=${named#*:}
  if ! cmake --build "$work/build" -j"$jobs" --target "$targeted" > "$work/mutant-build.log" 2>&1; then
    result="DOES NOT COMPILE"
  elif [ -n "$cases" ] && ! (cd "$work/build/tests" && timeout 900 "./$targeted" --run_test="$cases" > "$work/mutant-test.log" 2>&1); then
    first=$named
  elif ! (cd "$work/build" && ctest -R "^$targeted\$" --timeout 900 >> "$work/mutant-test.log" 2>&1); then
    first=$targeted
  elif [ -n "$equiv" ]; then
    result="$equiv (survives its test)"
  elif [ -n "$targeted_only" ]; then
    result="SURVIVED its test"
  elif ! cmake --build "$work/build" -j"$jobs" > "$work/mutant-build.log" 2>&1; then
    result="DOES NOT COMPILE"
  elif ! (cd "$work/build" && ctest -j"$jobs" -E "^$targeted\$" --stop-on-failure --timeout 900 >> "$work/mutant-test.log" 2>&1); then
    first=$(grep -m1 -E '\*\*\*Failed|Failed  |Exception|Not Run' "$work/mutant-test.log" | sed -E 's/.*Test +#[0-9]+: ([^ ]+).*/\1/' || true)
  else
    result="SURVIVED"
  fi
  secs=$(( $(date +%s) - start ))
  echo "[$id] $result ($secs s) $first"
  report+="| $id | $what | $result | $first | $secs |\n"
  if [[ "$result" == caught* ]]; then
    caught=$((caught + 1))
    [ -n "$equiv" ] && echo "[$id] caught although listed as equivalent: revisit its explanation"
  elif [[ "$result" == equivalent* ]]; then equivalent=$((equivalent + 1))
  else survived=$((survived + 1)); fi
  cp "$work/original" "$target"
  touch "$target"
done < "$work/tests/mutation/mutants.txt"  # the copy: editing the list during a run changes nothing
summary="$caught of $total mutants caught, $equivalent equivalent (explained in mutants.txt), $survived survived or not applied"
echo "$summary"
if [ -n "$out" ]; then
  elapsed=$(( $(date +%s) - run_start ))
  {
    echo "# Mutation run (\`bash tests/mutation/run.sh --out data/benchmarks/mutation.md\`)"
    echo
    echo "Written by tests/mutation/run.sh: $(date -u +%Y-%m-%dT%H:%M:%SZ), commit $(cd "$top" && git rev-parse --short=12 HEAD), $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)),"
    echo "$summary; the whole run $elapsed s ($(( elapsed / 60 )) min) with the copy's build and the unmutated baseline."
    echo "Each mutant's line of tests/mutation/mutants.txt names what it removes and the test expected to catch it; a mutant that"
    echo "no test can catch is marked equivalent there, with the reason, and shown so below.  The seconds are the mutant's own"
    echo "rebuild and tests."
    echo
    printf "%b" "$report"
  } > "$out"
fi
[ "$survived" -eq 0 ]
