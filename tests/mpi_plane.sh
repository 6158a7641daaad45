#!/usr/bin/env bash
# The MPI driver against the same run in one process: `mpirun -n 2 diskcert plane` (through diskcert,
# which hands over to diskcert-mpi) must give the same boxes, chains and verdict as `diskcert plane`,
# write one tile certificate per tile that `plane merge` merges to the same result, and a merged
# certificate that `diskcert check` accepts; `mpirun -n 2 diskcert regions` the rows of one process, its
# tiles and a merged certificate that check accepts; a command other than plane or regions is refused.
# Usage: mpi_plane.sh BUILD_DIR WORK_DIR [MPIEXEC]
set -euo pipefail
build=$1
work=$2
mpirun=${3:-mpirun}
rm -rf "$work" && mkdir -p "$work"
as_root=()
[ "$(id -u)" = 0 ] && as_root=(--allow-run-as-root)
run=(plane --region 3 --b-min 0.05 --b-max 0.07)
"$build/diskcert" "${run[@]}" --threads 1 --format json > "$work/one.json"
"$mpirun" "${as_root[@]}" -n 2 "$build/diskcert" "${run[@]}" --tiles 8 --out "$work/tiles" --format json > "$work/mpi.json"
# the same certificate but for the time taken and the tile note
strip() { grep -v -e '"seconds":' -e '"merged_from_tiles":' "$1" | sed 's/,$//'; }
if ! diff <(strip "$work/one.json") <(strip "$work/mpi.json") > "$work/diff.txt"; then
  echo "mpirun -n 2 diskcert plane differs from diskcert plane:"; head -c 2000 "$work/diff.txt"; exit 1
fi
n=$(ls "$work/tiles" | grep -c '^plane_region3_tile[0-7]of8\.json$')
[ "$n" = 8 ] || { echo "expected 8 tile certificates, found $n"; exit 1; }
"$build/diskcert" plane merge "$work/tiles" --out "$work/remerged.json" --format json > "$work/remerged_out.json"
diff <(strip "$work/mpi.json") <(strip "$work/remerged_out.json") > /dev/null || { echo "plane merge of the driver's tiles differs"; exit 1; }
"$build/diskcert" check "$work/tiles/plane_region3.json" > "$work/check.txt" || { echo "check refused the driver's certificate"; cat "$work/check.txt"; exit 1; }
# regions: one tile per region handed out; the rows (the CSV but for its seconds) those of one process,
# the tiles written, the merged certificate accepted by check
"$build/diskcert" regions --from 2 --to 4 --threads 1 --format csv | cut -d, -f1-15 > "$work/regions_one.csv"
"$mpirun" "${as_root[@]}" -n 2 "$build/diskcert" regions --from 2 --to 4 --out "$work/regions" --format csv | cut -d, -f1-15 > "$work/regions_mpi.csv"
diff "$work/regions_one.csv" "$work/regions_mpi.csv" > /dev/null || { echo "mpirun -n 2 diskcert regions differs from diskcert regions"; exit 1; }
n=$(ls "$work/regions" | grep -c '^regions_2-4_tile[0-2]of3\.json$')
[ "$n" = 3 ] || { echo "expected 3 regions tile certificates, found $n"; exit 1; }
"$build/diskcert" check "$work/regions/regions_2-4.json" > "$work/regions_check.txt" || { echo "check refused the driver's regions certificate"; cat "$work/regions_check.txt"; exit 1; }
if "$mpirun" "${as_root[@]}" -n 2 "$build/diskcert-mpi" eval --region 1 --b 1 > "$work/eval.txt" 2>&1; then
  echo "diskcert-mpi eval was not refused"; exit 1
fi
grep -q "only \`diskcert plane" "$work/eval.txt" || { echo "no clear message for a command that is not distributed:"; cat "$work/eval.txt"; exit 1; }
echo "mpi_plane: mpirun -n 2 gives the one-process certificates (plane, regions); tiles, merge and check agree"
