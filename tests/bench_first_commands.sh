#!/usr/bin/env bash
# The README's two commands on a clean clone, timed step by step:
#   bash tests/bench_first_commands.sh [--out FILE]   (default data/benchmarks/first_commands.md)
# Clones the committed HEAD into a temporary folder (nothing of this tree's build is reused), splits
# each of the README's two commands (its first sh block, as .ci/run runs them) at ' && ' and runs the
# parts one after the other there, each timed (wall and the CPU of its children).  The install step is
# timed too, but on a machine that has the packages already it measures apt, not the download.  The
# exit code is that of the first part that fails (the table is written up to it).
set -euo pipefail
out=data/benchmarks/first_commands.md
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "usage: bash tests/bench_first_commands.sh [--out FILE]" >&2; exit 2 ;;
  esac
done
top=$(cd "$(dirname "$0")/.." && pwd)
case "$out" in /*) ;; *) out="$top/$out" ;; esac
work=$(mktemp -d /tmp/diskcert-first.XXXXXX)
chmod 755 "$work"  # as a clone anywhere: test_output runs the program as an unprivileged user
trap 'rm -rf "$work"' EXIT
git clone -q "$top" "$work/clone"
cd "$work/clone"
commit=$(git rev-parse --short=12 HEAD)
mapfile -t cmds < <(awk '/^```sh$/{inblock=1; next} /^```$/{if (inblock) exit} inblock' README.md)
[ "${#cmds[@]}" -eq 2 ] || { echo "expected two commands in the README's first sh block" >&2; exit 1; }
rows="" rc=0 total=0
for i in 0 1; do
  mapfile -t parts < <(printf '%s\n' "${cmds[$i]}" | sed 's/ && /\n/g')
  for p in "${parts[@]}"; do
    /usr/bin/time -f '%e %U %S' -o "$work/t" bash -euo pipefail -c "$p" > "$work/log" 2>&1 || rc=$?
    read -r wall user sys < <(tail -1 "$work/t")
    total=$(echo "$total + $wall" | bc)
    cell=${p:0:110}
    rows+="| $((i + 1)) | \`${cell//|/\\|}\` | $wall | $(echo "$user + $sys" | bc) |\n"
    if [ "$rc" -ne 0 ]; then echo "failed ($rc): $p" >&2; tail -20 "$work/log" >&2; break 2; fi
  done
done
{
  echo "# The README's two commands, step by step, on a clean clone"
  echo
  echo "Measured by \`bash tests/bench_first_commands.sh\` on $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs),"
  echo "$(nproc) hardware threads, $(. /etc/os-release && echo "$PRETTY_NAME"), commit $commit, $(date -u +%Y-%m-%d)."
  echo "Wall seconds of each part, and the CPU seconds (user + system) of its processes.  The packages were"
  echo "already installed, so the first row measures apt alone; a fresh machine adds the download."
  echo
  echo "| command | part | wall s | CPU s |"
  echo "|---|---|---|---|"
  printf "%b" "$rows"
  echo
  echo "Total wall time: $total s$([ "$rc" -ne 0 ] && echo " (stopped at a failing part, exit $rc)")."
} > "$out"
echo "wrote $out"
exit "$rc"
