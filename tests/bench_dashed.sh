#!/usr/bin/env bash
# The dashed curves delta = 0 decided beyond fourth order, as whole processes:
#   bash tests/bench_dashed.sh [--repeat N] [--out FILE] [REGION...]
# (default regions 1..3, data/benchmarks/dashed.md).  Each run is `diskcert dashed --region L --threads 2
# --digits 8`; the table gives the verdict along the curve, the boxes, each special point's kind, a
# and the criterion's value (outward, 8 digits) and verdict, the time of each step and the median wall time.
set -euo pipefail
repeat=1
out=data/benchmarks/dashed.md
regions=()
usage="usage: bash tests/bench_dashed.sh [--repeat N] [--out FILE] [REGION...]"
. "$(dirname "$0")/bench_lib.sh"
rest=()
while [ $# -gt 0 ]; do
  case "$1" in
    --repeat|--out) rest+=("$1" "$2"); shift 2 ;;
    [0-9]*) regions+=("$1"); shift ;;
    *) echo "$usage" >&2; exit 2 ;;
  esac
done
bench_args "${rest[@]+"${rest[@]}"}"
[ ${#regions[@]} -gt 0 ] || regions=(1 2 3)
cd "$(dirname "$0")/.."
bin=./build/diskcert
[ -x "$bin" ] || { echo "build first: cmake -S . -B build && cmake --build build -j2" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
{
  echo "# The dashed curves delta = 0, decided beyond fourth order"
  echo
  echo "Machine: $(machine_line "$bin")."
  echo "Command: \`diskcert dashed --region L --threads 2 --digits 8\`, $repeat run(s) each, median wall time (the target: <= 60 s a curve)."
  echo
  echo "| region | along the curve | boxes (stable / empty / special / undecided) | special points: kind a value verdict | chain / special / boxes s | wall s |"
  echo "|---|---|---|---|---|---|"
} > "$work/table.md"
for l in "${regions[@]}"; do
  times=()
  for _ in $(seq "$repeat"); do
    t0=$EPOCHREALTIME
    code=0
    "$bin" dashed --region "$l" --threads 2 --digits 8 > "$work/out.txt" || code=$?
    [ "$code" -le 5 ] || { echo "dashed --region $l failed ($code)" >&2; exit 1; }
    times+=("$(awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN {print b - a}')")
  done
  t=$(printf '%s\n' "${times[@]}" | median)
  # the row from the text output: counts, special points (kind, a, criterion = value, verdict), steps
  row=$(awk '
    function between(s, from, to,   i, j) { i = index(s, from); if (!i) return ""; s = substr(s, i + length(from)); j = index(s, to); return j ? substr(s, 1, j - 1) : s }
    /^  [0-9]+ boxes:/ { gsub(",", ""); boxes = $1 " (" $3 " / " $5 " / " $7 " / " $9 ")" }
    /^  (1:6|1:3|crossing|beta2_zero):/ {
      kind = $1; sub(/:$/, "", kind)
      if ($2 == "not") entry = kind " not located"
      else {
        rest = substr($0, index($0, ", b in ") + 7); rest = substr(rest, index(rest, ": ") + 2); n = split($0, w, ", ")
        entry = kind " a=" between($0, "a in ", ", b in") " " between(rest, "", ", order") " " w[n]
      }
      pts = pts sep entry; sep = "; "
    }
    /^verdict along the curve:/ {
      verdict = $5
      steps = sprintf("%.1f / %.1f / %.1f", between($0, "chain ", " s"), between($0, "special points ", " s"), between($0, "boxes ", " s"))
    }
    END { print verdict " | " boxes " | " pts " | " steps }' "$work/out.txt")
  echo "| $l | $row | $t |" >> "$work/table.md"
done
cp "$work/table.md" "$out"
cat "$out"
