# Shared by the whole-process benchmarks (tests/bench_cold.sh, tests/bench_main_job.sh); sourced, not run.
# wall_seconds CMD...  : wall time of one run of CMD (stdout discarded), in seconds
# median               : the median of the numbers on stdin
# machine_line BIN     : CPU model, hardware threads, OS, the diskcert build and the UTC date, one line
wall_seconds() {  # bash's own clock (no process started around the timed one)
  local t0 t1
  t0=$EPOCHREALTIME
  "$@" > /dev/null
  t1=$EPOCHREALTIME
  awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}'
}
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
machine_line() {
  echo "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) hardware threads, $(. /etc/os-release && echo "$PRETTY_NAME"), $("$1" --version | head -2 | tr '\n' ' '), $(date -u +%Y-%m-%d)"
}
# bench_args "$@": --repeat N and --out FILE into $repeat and $out, --baseline BIN into $baseline
# (when the caller sets allow_baseline=1); anything else prints $usage and exits 2.
bench_args() {
  while [ $# -gt 0 ]; do
    case "$1" in
      --repeat) repeat="$2"; shift 2 ;;
      --out) out="$2"; shift 2 ;;
      --baseline) [ "${allow_baseline:-0}" = 1 ] || { echo "$usage" >&2; exit 2; }; baseline="$2"; shift 2 ;;
      *) echo "$usage" >&2; exit 2 ;;
    esac
  done
}
