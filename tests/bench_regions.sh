#!/usr/bin/env bash
# The whole resonance curve of regions 1-10, b in (0, HI], certified as whole processes:
#   bash tests/bench_regions.sh [--repeat N] [--out FILE] [--hi HI] [REGION...]
# (default regions 1..10, HI = inf, data/benchmarks/regions.md).  Each run is `diskcert certify --region L
# --range 0,HI --threads 2 --higher-order`: the small-b tail, the paper route's boxes to b = 20, then (HI =
# inf) the large-b tail in eps = 1/(ab) or (HI finite) the map route's boxes; the table gives the verdict,
# the boxes, the number of sections, the section's certified ends (10 digits, rounded outward), the
# sixth-order verdict at each end, the large-b tail's least margin and the median wall time.
set -euo pipefail
repeat=1
out=data/benchmarks/regions.md
hi=inf
regions=()
usage="usage: bash tests/bench_regions.sh [--repeat N] [--out FILE] [--hi HI] [REGION...]"
. "$(dirname "$0")/bench_lib.sh"
rest=()
while [ $# -gt 0 ]; do
  case "$1" in
    --repeat|--out) rest+=("$1" "$2"); shift 2 ;;
    --hi) hi="$2"; shift 2 ;;
    [0-9]*) regions+=("$1"); shift ;;
    *) echo "$usage" >&2; exit 2 ;;
  esac
done
bench_args "${rest[@]+"${rest[@]}"}"
[ ${#regions[@]} -gt 0 ] || regions=(1 2 3 4 5 6 7 8 9 10)
cd "$(dirname "$0")/.."
bin=./build/diskcert
[ -x "$bin" ] || { echo "build first: cmake -S . -B build && cmake --build build -j2" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
{
  if [ "$hi" = inf ]; then span="(0, inf)"; else span="(0, $hi]"; fi
  echo "# The whole resonance curve of each region, b in $span"
  echo
  echo "Machine: $(machine_line "$bin")."
  echo "Command: \`diskcert certify --region L --range 0,$hi --threads 2 --digits 10 --higher-order\`, $repeat run(s) each, median wall time."
  echo "Ends: brackets of the certified zeros of delta + rho (left) and delta - rho (right), existence and uniqueness proved."
  echo
  echo "Sixth-order verdicts at the ends: Delta6 over each end's bracket (doc/higher-order.md)."
  echo
  echo "Large-b tail (HI = inf): [20, inf) in eps = 1/(ab), its least margin delta/(ab)^2 - rho/(ab)^2 over the cover of [0, eps(20)] (doc/tails.md, section 3)."
  echo
  echo "| region | whole curve | boxes | sections | left end | right end | delta = 0 crossing | sixth order: left / right | large-b tail margin | s |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
} > "$work/table.md"
for l in "${regions[@]}"; do
  times=()
  for _ in $(seq "$repeat"); do
    t0=$EPOCHREALTIME
    "$bin" certify --region "$l" --range "0,$hi" --threads 2 --digits 10 --higher-order > "$work/out.txt"
    times+=("$(awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN {print b - a}')")
  done
  t=$(printf '%s\n' "${times[@]}" | median)
  verdict=$(sed -n 's/^whole curve on b in [^:]*: \([a-z ]*\) (\([0-9]*\) boxes.*/\1|\2/p' "$work/out.txt")
  end_of() { sed -n "s/^  $1 *b in \(.*\)  exists.*/\1/p" "$work/out.txt" | tr '\n' ' '; }
  sixth_of() { sed -n "s/^sixth-order test at the $1 end near [^:]*: \([a-z]*\) .*/\1/p" "$work/out.txt" | tr '\n' ' '; }
  sections=$(grep -c "^  left end " "$work/out.txt" || true)
  margin=$(sed -n 's/^  large-b tail .*, margin \[\([^,]*\),.*/\1/p' "$work/out.txt")
  echo "| $l | ${verdict%%|*} | ${verdict##*|} | $sections | $(end_of 'left end') | $(end_of 'right end') | $(end_of 'delta = 0') | $(sixth_of left)/ $(sixth_of right)| ${margin:--} | $t |" >> "$work/table.md"
done
cp "$work/table.md" "$out"
cat "$out"
