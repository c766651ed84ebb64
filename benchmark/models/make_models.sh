#!/bin/sh
# Write benchmark surface meshes of bench_part.geo with about 0.1, 0.5, 1 and 2 million triangles.
# Usage: benchmark/models/make_models.sh OUTDIR
# Output: OUTDIR/bench_part_100k.msh, _500k, _1m, _2m (MSH 4.1 ASCII, -save_all), and the
# triangle count and meshing time of each. The .msh files are large (up to ~170 MB): do not commit.
# clscale values found by trial with gmsh 4.8.4 (Debian 12); triangles ~= 310-330 / clscale^2.
# Measured (gmsh 4.8.4, this machine, one run, sequential): 100k: 103096 tri, 4 s; 500k: 486529 tri,
# 21 s; 1m: 980765 tri, 50 s; 2m: 1913183 tri, 146 s (whole script about 3 min 40 s).
set -e
if [ $# -ne 1 ]; then echo "usage: $0 OUTDIR" >&2; exit 1; fi
OUT=$1
HERE=$(cd "$(dirname "$0")" && pwd)
GMSH=${GMSH:-gmsh}
mkdir -p "$OUT"
for spec in 100k:0.0566 500k:0.0253 1m:0.0179 2m:0.01265; do
  name=${spec%%:*}; cs=${spec#*:}
  f="$OUT/bench_part_$name.msh"
  t0=$(date +%s)
  "$GMSH" "$HERE/bench_part.geo" -2 -format msh41 -save_all -clscale "$cs" -o "$f" > "$OUT/bench_part_$name.log" 2>&1
  t1=$(date +%s)
  # count triangles (element type 2) in $Elements
  ntri=$(awk '/^\$Elements/ {e=1; getline; next} /^\$EndElements/ {e=0}
              e && NF==4 && $3==2 {n+=$4; for(i=0;i<$4;i++) getline} END {print n+0}' "$f")
  echo "$f: clscale $cs, $ntri triangles, $((t1 - t0)) s"
done
