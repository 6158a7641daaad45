#!/usr/bin/env bash
# The dashed curves delta = 0 decided beyond fourth order, as whole processes:
#   bash tests/bench_dashed.sh [--repeat N] [--out FILE] [REGION...]
# (default regions 1..3, data/benchmarks/dashed.md).  Each run is `diskcert dashed --region L --threads 2
# --format json`; the table gives the verdict along the curve, the boxes, each special point's kind, a
# (outward, 8 digits), criterion value and verdict, the time of each step and the median wall time.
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
  echo "Command: \`diskcert dashed --region L --threads 2 --format json\`, $repeat run(s) each, median wall time (the target: <= 60 s a curve)."
  echo
  echo "| region | along the curve | boxes (stable / empty / special / undecided) | special points: kind a value verdict | chain / special / boxes s | wall s |"
  echo "|---|---|---|---|---|---|"
} > "$work/table.md"
for l in "${regions[@]}"; do
  times=()
  for _ in $(seq "$repeat"); do
    t0=$EPOCHREALTIME
    code=0
    "$bin" dashed --region "$l" --threads 2 --format json > "$work/out.json" || code=$?
    [ "$code" -le 5 ] || { echo "dashed --region $l failed ($code)" >&2; exit 1; }
    times+=("$(awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN {print b - a}')")
  done
  t=$(printf '%s\n' "${times[@]}" | median)
  row=$(python3 - "$work/out.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
c = d["box_counts"]
pts = "; ".join(f'{p["kind"]} a={p["a"]["lo"][:10]} {p.get("criterion","")}={float(p["value"]["lo"]):.4g} {p["verdict"]}' if p.get("located") else f'{p["kind"]} not located' for p in d["special_points"])
steps = " / ".join(f'{s["seconds"]:.1f}' for s in d["timings"])
print(f'{d["verdict_along_curve"]} | {d["boxes"]} ({c["stable"]} / {c["empty"]} / {c["special"]} / {c["undecided"]}) | {pts} | {steps}')
PY
)
  echo "| $l | $row | $t |" >> "$work/table.md"
done
cp "$work/table.md" "$out"
cat "$out"
