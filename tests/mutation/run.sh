#!/usr/bin/env bash
# Mutation run: applies each one-line mutant of tests/mutation/mutants.txt to a copy of the tree,
# rebuilds, runs the test suite (ctest, stopping at the first failure) and reports whether the
# suite caught it.  Every mutant must be caught; the exit code is 1 if one survived (or could
# not be applied), 0 otherwise.  Long (about 2-4 minutes a mutant on 2 cores): run on demand,
#   bash tests/mutation/run.sh [--out FILE] [--only ID[,ID...]] [--jobs N]
# The working tree is never modified (the copy lives in a temporary directory).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
out="" only="" jobs=2
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    --only) only=",$2,"; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
work=$(mktemp -d /tmp/diskcert-mutation.XXXXXX)
trap 'rm -rf "$work"' EXIT
(cd "$top" && git ls-files -z | xargs -0 -I{} cp --parents {} "$work/")
cp -r "$top/.git" "$work/.git" 2>/dev/null || true
echo "mutation run in $work"
cmake -S "$work" -B "$work/build" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/build" -j"$jobs" > "$work/build.log" 2>&1 || { echo "the unmutated tree does not build" >&2; exit 1; }
report="| mutant | what it removes | result | first failing test |\n|---|---|---|---|\n"
caught=0 total=0 survived=0
while IFS= read -r line; do
  case "$line" in ''|'#'*) continue ;; esac
  # fields separated by ' | '; '\|' inside a field stands for a literal '|'
  IFS=$'\x1f' read -r id file from to what < <(printf '%s' "$line" | sed 's/\\|/\x1e/g; s/ | /\x1f/g' | tr -d '\n') || true
  from=${from//$'\x1e'/|}; to=${to//$'\x1e'/|}
  id=$(echo "$id" | xargs); file=$(echo "$file" | xargs)
  [ -n "$only" ] && [[ "$only" != *",$id,"* ]] && continue
  total=$((total + 1))
  target="$work/$file"
  cp "$target" "$work/original"
  n=$(FROM="$from" perl -0ne '$c = () = /\Q$ENV{FROM}\E/g; print $c' "$target")
  if [ "$n" != "1" ]; then
    echo "[$id] the text occurs $n times in $file: not applied"
    report+="| $id | $what | NOT APPLIED ($n matches) | |\n"
    survived=$((survived + 1))
    continue
  fi
  FROM="$from" TO="$to" perl -0pi -e 's/\Q$ENV{FROM}\E/$ENV{TO}/' "$target"
  start=$(date +%s)
  result="caught" first=""
  if ! cmake --build "$work/build" -j"$jobs" > "$work/mutant-build.log" 2>&1; then
    result="caught (does not compile)"
  else
    # the targeted suite first (seconds), then everything else
    if (cd "$work/build" && ctest -R '^test_soundness$' --timeout 600 > "$work/mutant-test.log" 2>&1 &&
        ctest -j"$jobs" -E '^test_soundness$' --stop-on-failure --timeout 600 >> "$work/mutant-test.log" 2>&1); then
      result="SURVIVED"
    fi
    first=$(grep -m1 -E '\*\*\*Failed|Failed  |Exception|Not Run' "$work/mutant-test.log" | sed -E 's/.*Test +#[0-9]+: ([^ ]+).*/\1/' || true)
  fi
  secs=$(( $(date +%s) - start ))
  echo "[$id] $result ($secs s) $first"
  report+="| $id | $what | $result | $first |\n"
  if [[ "$result" == caught* ]]; then caught=$((caught + 1)); else survived=$((survived + 1)); fi
  cp "$work/original" "$target"
  touch "$target"
done < "$here/mutants.txt"
summary="$caught of $total mutants caught"
echo "$summary"
if [ -n "$out" ]; then
  { echo "# Mutation run"; echo; echo "$(date -u +%Y-%m-%dT%H:%M:%SZ), commit $(cd "$top" && git rev-parse --short=12 HEAD), $summary."; echo; printf "%b" "$report"; } > "$out"
fi
[ "$survived" -eq 0 ]
