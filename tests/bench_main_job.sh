#!/usr/bin/env bash
# Whole-process times of the README's main job, step by step, on this machine:
#   bash tests/bench_main_job.sh [--repeat N] [--out FILE]   (default 1 repeat, data/benchmarks/main_job.md)
# Each step runs as a fresh process from a built tree (./build/diskcert), N times; the median of the
# wall times is reported with the machine (CPU model, hardware threads, OS) and the commit.
set -euo pipefail
repeat=1
out=data/benchmarks/main_job.md
usage="usage: bash tests/bench_main_job.sh [--repeat N] [--out FILE]"
. "$(dirname "$0")/bench_lib.sh"
bench_args "$@"
cd "$(dirname "$0")/.."
bin=./build/diskcert
[ -x "$bin" ] || { echo "build first: cmake -S . -B build && cmake --build build -j2" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
step() {  # name, command...
  local name="$1"; shift
  local times=()
  for _ in $(seq "$repeat"); do times+=("$(wall_seconds "$@")"); done
  printf '| %s | %.3f |\n' "$name" "$(printf '%s\n' "${times[@]}" | median)" >> "$work/rows"
}
step "prove proofs (20 claims, certificates rechecked)" "$bin" prove proofs --out "$work/reports" --threads 2
step "diagram (regions 1-3, plane shading)" "$bin" diagram --out "$work/reports" --plane "$work/reports" --threads 2
step "check reports (every certificate again)" "$bin" check "$work/reports" --threads 2
step "certify --region 1 (b in [0.05, 20])" "$bin" certify --region 1 --threads 2
step "certify --region 2" "$bin" certify --region 2 --threads 2
step "certify --region 3" "$bin" certify --region 3 --threads 2
step "eval --region 1 --b 1.18188 (one point, double intervals)" "$bin" eval --region 1 --b 1.18188
{
  echo "# Whole-process times of the main job"
  echo
  echo "Measured by \`bash tests/bench_main_job.sh --repeat $repeat\` (median of $repeat fresh process(es) per step, 2 threads)"
  echo "on $(machine_line "$bin")."
  echo
  echo "| step | seconds |"
  echo "|---|---|"
  cat "$work/rows"
} > "$out"
cat "$out"
