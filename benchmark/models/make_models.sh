#!/bin/sh
# Write benchmark surface meshes of bench_part.geo with about 0.1, 0.5, 1 and 2 million triangles.
# Usage: benchmark/models/make_models.sh OUTDIR
# Output: OUTDIR/bench_part_100k.msh, _500k, _1m, _2m (MSH 4.1 ASCII, -save_all), and the
# triangle count and meshing time of each. The .msh files are large (up to ~170 MB): do not commit.
# clscale values with gmsh 4.8.4 (Debian 12); triangles ~= 500 / clscale^2. Measured (this machine,
# one run): 100k: 159966 triangles, 8 s; 500k: 792664, 36 s; 1000k: 1006352, 63 s; 1m: 1569748, 58 s;
# 2m: 3136300, 148 s. (The names are the targets of an earlier, wrong count; 1000k is the 1 M model.)
set -e
if [ $# -ne 1 ]; then echo "usage: $0 OUTDIR" >&2; exit 1; fi
OUT=$1
HERE=$(cd "$(dirname "$0")" && pwd)
GMSH=${GMSH:-gmsh}
mkdir -p "$OUT"
for spec in 100k:0.0566 500k:0.0253 1000k:0.0224 1m:0.0179 2m:0.01265; do
  name=${spec%%:*}; cs=${spec#*:}
  f="$OUT/bench_part_$name.msh"
  t0=$(date +%s)
  "$GMSH" "$HERE/bench_part.geo" -2 -format msh41 -save_all -clscale "$cs" -o "$f" > "$OUT/bench_part_$name.log" 2>&1
  t1=$(date +%s)
  # count triangles (element type 2) in $Elements, block by block
  ntri=$(awk '/^\$Elements/ {getline; st=1; next} /^\$EndElements/ {st=0}
              st == 1 { if(rem > 0) { rem--; next } split($0, f, " "); if(f[3] == 2) n += f[4]; rem = f[4] }
              END {print n+0}' "$f")
  echo "$f: clscale $cs, $ntri triangles, $((t1 - t0)) s"
done
