#!/usr/bin/env bash
# Whole-process times of `diskcert plane` (the plane of each region, box by box) on this machine:
#   bash tests/bench_plane.sh [--repeat N] [--out FILE] [SET...]   (default data/benchmarks/plane_script.md;
#   data/benchmarks/plane.md holds the rows measured by hand, with their commits, and is not overwritten)
# A SET is REGION:ETA:B_MIN:B_MAX; default: the defaults (eta 1e-3, b in [1e-3, 20]) for regions 1-3.
# Each run is a fresh process with 2 threads; the median wall time is reported with the verdict, the
# boxes evaluated and kept, and the delta = 0 chains.  Then, when diskcert-mpi was built, the speed-up of
# the MPI driver from 1 to 2 processes (one thread each) on region 2, b in [0.55, 0.7].
set -euo pipefail
repeat=1
out=data/benchmarks/plane_script.md
sets=()
usage="usage: bash tests/bench_plane.sh [--repeat N] [--out FILE] [REGION:ETA:B_MIN:B_MAX...]"
. "$(dirname "$0")/bench_lib.sh"
rest=()
while [ $# -gt 0 ]; do
  case "$1" in
    --repeat|--out) rest+=("$1" "$2"); shift 2 ;;
    *:*:*:*) sets+=("$1"); shift ;;
    *) echo "$usage" >&2; exit 2 ;;
  esac
done
bench_args "${rest[@]+"${rest[@]}"}"
[ ${#sets[@]} -gt 0 ] || sets=(1:1e-3:1e-3:20 2:1e-3:1e-3:20 3:1e-3:1e-3:20)
cd "$(dirname "$0")/.."
bin=./build/diskcert
[ -x "$bin" ] || { echo "build first: cmake -S . -B build && cmake --build build -j2" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for s in "${sets[@]}"; do
  IFS=: read -r region eta bmin bmax <<< "$s"
  args=(plane --region "$region" --eta "$eta" --b-min "$bmin" --b-max "$bmax" --threads 2)
  times=()
  for _ in $(seq "$repeat"); do
    t0=$EPOCHREALTIME
    "$bin" "${args[@]}" > "$work/out.txt" || true
    t1=$EPOCHREALTIME
    times+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')")
  done
  verdict=$(head -1 "$work/out.txt" | sed 's/.*: //')
  kept=$(awk '/ boxes, area/ {n += $2} END {print n}' "$work/out.txt")
  undecided=$(awk '/^  undecided:/ {print $2}' "$work/out.txt")
  evaluated=$(awk '/boxes evaluated/ {print $1}' "$work/out.txt")
  chains=$(awk '/delta = 0 chains:/ {print $5}' "$work/out.txt")
  printf '| %s | %s | [%s, %s] | %s | %s | %s | %s | %s | %.1f |\n' "$region" "$eta" "$bmin" "$bmax" "$verdict" "$evaluated" "$kept" "$undecided" "$chains" \
    "$(printf '%s\n' "${times[@]}" | median)" >> "$work/rows"
done
if [ -x ./build/diskcert-mpi ] && command -v mpirun > /dev/null; then
  as_root=()
  [ "$(id -u)" = 0 ] && as_root=(--allow-run-as-root)
  for k in 1 2; do
    times=()
    for _ in $(seq "$repeat"); do
      times+=("$(wall_seconds mpirun "${as_root[@]}" -n "$k" "$bin" plane --region 2 --b-min 0.55 --b-max 0.7 --tiles 32)")
    done
    printf '%s\n' "${times[@]}" | median > "$work/mpi$k"
  done
  mpi_row="| region 2, b in [0.55, 0.7], 32 tiles | $(printf '%.1f' "$(cat "$work/mpi1")") | $(printf '%.1f' "$(cat "$work/mpi2")") | $(awk -v a="$(cat "$work/mpi1")" -v b="$(cat "$work/mpi2")" 'BEGIN {printf "%.2f", a / b}') |"
fi
{
  echo "# Whole-process times of \`diskcert plane\`"
  echo
  echo "Measured by \`bash tests/bench_plane.sh --repeat $repeat\` (median of $repeat fresh process(es) per set, 2 threads)"
  echo "on $(machine_line "$bin")."
  echo
  echo "| region | eta | b | verdict | boxes evaluated | boxes kept | undecided | delta = 0 chains | seconds |"
  echo "|---|---|---|---|---|---|---|---|---|"
  cat "$work/rows"
  if [ -n "${mpi_row:-}" ]; then
    echo
    echo "The MPI driver (\`mpirun -n K diskcert plane ...\`, one thread per process, rank 0 computing tiles as well):"
    echo
    echo "| run | 1 process (s) | 2 processes (s) | speed-up |"
    echo "|---|---|---|---|"
    echo "$mpi_row"
  fi
} > "$out"
cat "$out"
