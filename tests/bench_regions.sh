#!/usr/bin/env bash
# The resonance curves of many regions, each on b in (0, inf), certified and rechecked as whole processes,
# compared with the law of l -> infinity (doc/regions.md), and the cost of a region as l grows:
#   bash tests/bench_regions.sh [--to L] [--dashed-to D] [--cost "L1 L2 ..."] [--out FILE]
# (defaults: regions 1..50, dashed curves of regions 1..3, cost rows 100 200 400,
# data/benchmarks/regions.md with regions.csv and regions.svg beside it).
#   1. diskcert regions --from 1 --to L --threads 2 --out DIR, then diskcert check on its certificate;
#   2. diskcert regions --from 1 --to D --dashed (the dashed curves and their special points);
#   3. one region at a time for each cost row, and the quadrature's node evaluations of one evaluation
#      there (eval --format json, proof.quadrature.node_evaluations).
set -euo pipefail
to=50
dashed_to=3
cost="100 200 400"
out=data/benchmarks/regions.md
usage="usage: bash tests/bench_regions.sh [--to L] [--dashed-to D] [--cost \"L1 L2 ...\"] [--out FILE]"
while [ $# -gt 0 ]; do
  case "$1" in
    --to) to="$2"; shift 2 ;;
    --dashed-to) dashed_to="$2"; shift 2 ;;
    --cost) cost="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) echo "$usage" >&2; exit 2 ;;
  esac
done
cd "$(dirname "$0")/.."
. tests/bench_lib.sh
bin=./build/diskcert
[ -x "$bin" ] || { echo "build first: cmake -S . -B build && cmake --build build -j2" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
timed() {  # timed FILE CMD...: runs CMD, its output into FILE and its exit code into FILE.rc; prints its wall seconds
  local f="$1" t0 rc=0
  shift
  t0=$EPOCHREALTIME
  "$@" > "$f" || rc=$?
  echo "$rc" > "$f.rc"
  awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN {printf "%.1f", b - a}'
}
t_all=$(timed "$work/all.txt" "$bin" regions --from 1 --to "$to" --threads 2 --digits 10 --out "$work/all")
rc_all=$(cat "$work/all.txt.rc")
t_check=$(timed "$work/check.txt" "$bin" check "$work/all/regions_1-$to.json" --threads 2)
rc_check=$(cat "$work/check.txt.rc")
t_dashed=$(timed "$work/dashed.md" "$bin" regions --from 1 --to "$dashed_to" --dashed --threads 2 --digits 8 --format md)
csv="$work/all/regions_1-$to.csv"
# the law (doc/regions.md, section 3) and l^3 times the residual of its two terms, from the brackets' centres
law_rows() {
  awk -F, 'NR > 1 {
    pi = atan2(0, -1); th = atan2(0.5, 1) / 2
    cL = (8 * th - 64 / 25) / pi^2; cR = (8 * th - 82 / 45) / pi^2; C = 4 * (16 / 25 - 41 / 90) / pi^2
    l = $1; L = ($5 + $6) / 2; R = ($7 + $8) / 2
    printf "| %d | %.7f | %.7f | %.7f | %.5f | %.5f | %.5f |\n", l, l * L, l * R, l^2 * (R - L),
      l^3 * (L - 4 / (pi * l) - cL / l^2), l^3 * (R - 4 / (pi * l) - cR / l^2), l^3 * ((R - L) - C / l^2)
  }' "$1"
}
{
  echo "# The resonance curves of regions 1-$to, each on b in (0, inf)"
  echo
  echo "Machine: $(machine_line "$bin")."
  echo
  echo "Command: \`diskcert regions --from 1 --to $to --threads 2 --out DIR\`, one whole process: $t_all s (exit $rc_all)."
  echo "Recheck: \`diskcert check DIR/regions_1-$to.json --threads 2\`: $t_check s (exit $rc_check): $(tail -1 "$work/check.txt" | sed "s|^.*/||")"
  echo
  grep '^totals' "$work/all.txt" | sed 's/^totals: /Totals: /'
  echo
  echo "Each row: region l's whole curve (0, inf) as \`certify --range 0,inf --higher-order\` certifies it, the boxes by the"
  echo "exact impact map from b = 4/l on (doc/regions.md, section 2). Ends: the brackets of the zeros of delta + rho (left)"
  echo "and delta - rho (right), width <= 1e-30, existence and uniqueness proved, shown to 10 digits rounded outward (the"
  echo "CSV and JSON carry every digit); seconds per region, in-process."
  echo
  sed -n '/^| region/,/^$/p' "$work/all/regions_1-$to.md"
  echo "## The law as l -> infinity against the rows"
  echo
  echo "The law (doc/regions.md, section 3): b_L = 4/(pi l) + c_L/l^2 + O(1/l^3), b_R likewise with c_R, b_R - b_L = C/l^2 +"
  echo "O(1/l^3); c_L = (8 theta - 64/25)/pi^2, c_R = (8 theta - 82/45)/pi^2, C = 4 (16/25 - 41/90)/pi^2, theta = atan(1/2)/2."
  echo "The columns res. are l^3 times the residual of the two terms, (b_L - 4/(pi l) - c_L/l^2) and so on: they settle"
  echo "at the third-order coefficients. Computed in doubles from the brackets' centres: an illustration, not a bound."
  echo
  echo "| l | l b_L | l b_R | l^2 (b_R - b_L) | l^3 res. b_L | l^3 res. b_R | l^3 res. width |"
  echo "|---|---|---|---|---|---|---|"
  law_rows "$csv"
  echo
  echo "![b_L, b_R and the width against l](regions.svg)"
  echo
  echo "## The cost as l grows"
  echo
  echo "One region per whole process (\`diskcert regions --from L --to L --threads 2\`); node evaluations of the paper"
  echo "route's quadrature in one evaluation at b = 4/(pi L) (\`eval --region L --b B --format json\`). Seconds: in the run above"
  echo "for l <= $to (per region, in-process), one whole process beyond."
  echo
  echo "| l | whole curve | sections | left / right (sixth order) | quadrature node evaluations | s |"
  echo "|---|---|---|---|---|---|"
  for l in 1 10 50 $cost; do
    b=$(awk -v l="$l" 'BEGIN {printf "%.10g", 4 / (atan2(0, -1) * l)}')
    nodes=$("$bin" eval --region "$l" --b "$b" --format json | grep -o '"node_evaluations": *[0-9]*' | grep -o '[0-9]*$')
    if [ "$l" -le "$to" ]; then
      row=$(awk -F, -v l="$l" '$1 == l {print ($3 == "true" ? "certified" : "NOT certified") " | " $4 " | " $13 " / " $14 " | NODES | " $16}' "$csv")
    else
      s=$(timed "$work/cost.csv" "$bin" regions --from "$l" --to "$l" --threads 2 --format csv)
      row=$(awk -F, -v s="$s" 'NR == 2 {print ($3 == "true" ? "certified" : "NOT certified") " | " $4 " | " $13 " / " $14 " | NODES | " s}' "$work/cost.csv")
    fi
    echo "| $l | ${row/NODES/$nodes} |"
  done
  echo
  echo "## The dashed curves of regions 1-$dashed_to (\`diskcert regions --from 1 --to $dashed_to --dashed\`: $t_dashed s)"
  echo
  sed -n '/^| region/,$p' "$work/dashed.md"
} > "$work/table.md"
cp "$work/table.md" "$out"
cp "$csv" "$(dirname "$out")/regions.csv"
cp "$work/all/regions_1-$to.svg" "$(dirname "$out")/regions.svg"
cat "$out"
