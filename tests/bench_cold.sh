#!/usr/bin/env bash
# Whole-process (cold) times of the commands a user waits for, median of N fresh processes each:
#   bash tests/bench_cold.sh [--repeat N] [--baseline BIN] [--out FILE]
# (default 7 repeats, data/benchmarks/cold.md).  With --baseline, another diskcert binary (e.g. a build
# of an earlier commit) is run interleaved with ./build/diskcert on the same commands, and the ratio
# of the medians is reported.
set -euo pipefail
repeat=7
baseline=""
out=data/benchmarks/cold.md
usage="usage: bash tests/bench_cold.sh [--repeat N] [--baseline BIN] [--out FILE]"
allow_baseline=1
. "$(dirname "$0")/bench_lib.sh"
bench_args "$@"
cd "$(dirname "$0")/.."
bin=./build/diskcert
[ -x "$bin" ] || { echo "build first: cmake -S . -B build && cmake --build build -j2" >&2; exit 2; }
commands=(
  "eval --region 1 --b 1.18188"
  "eval --region 1 --b 1.18188 --prec 256"
  "eval --region 3 --b 0.42 --prec 256"
  "certify --region 1 --endpoints-only --threads 2"
  "certify --region 2 --endpoints-only --threads 2"
  "certify --region 3 --endpoints-only --threads 2"
)
rows=""
for c in "${commands[@]}"; do
  read -r -a words <<< "$c"
  new=(); old=()
  for _ in $(seq "$repeat"); do
    new+=("$(wall_seconds "$bin" "${words[@]}")")
    [ -n "$baseline" ] && old+=("$(wall_seconds "$baseline" "${words[@]}")")
  done
  m_new=$(printf '%s\n' "${new[@]}" | median)
  if [ -n "$baseline" ]; then
    m_old=$(printf '%s\n' "${old[@]}" | median)
    rows+=$(printf '| `%s` | %.1f | %.1f | %.2f |' "$c" "$(awk -v x="$m_new" 'BEGIN {print x * 1000}')" "$(awk -v x="$m_old" 'BEGIN {print x * 1000}')" \
      "$(awk -v a="$m_new" -v b="$m_old" 'BEGIN {print a / b}')")$'\n'
  else
    rows+=$(printf '| `%s` | %.1f |' "$c" "$(awk -v x="$m_new" 'BEGIN {print x * 1000}')")$'\n'
  fi
done
floor=()  # the cost of starting any process here: a lower bound for every row
for _ in $(seq "$repeat"); do floor+=("$(wall_seconds /bin/true)"); done
m_floor=$(printf '%s\n' "${floor[@]}" | median)
{
  echo "# Whole-process times (cold: a fresh process per run)"
  echo
  echo "Measured by \`bash tests/bench_cold.sh --repeat $repeat${baseline:+ --baseline ...}\`: median of $repeat fresh processes per command"
  echo "on $(machine_line "$bin")$( [ -n "$baseline" ] && echo "; baseline: $("$baseline" --version | sed -n 2p)")."
  echo
  if [ -n "$baseline" ]; then
    echo "| command | ms | baseline ms | ratio |"
    echo "|---|---|---|---|"
  else
    echo "| command | ms |"
    echo "|---|---|"
  fi
  printf '%s' "$rows"
  echo
  printf 'A process that does nothing (`/bin/true`, timed the same way) takes %.1f ms here: no row can be faster.\n' "$(awk -v x="$m_floor" 'BEGIN {print x * 1000}')"
} > "$out"
cat "$out"
