#!/usr/bin/awk -f
# Dump the $Entities section of a gmsh MSH 4.1 ASCII file in readable form.
# Usage: awk -f entities.awk FILE.msh
# Prints: counts, then per point/curve/surface/volume: tag, bbox, bounding entities.
# Bboxes are rounded to 4 decimals; a coordinate range with |max-min| < 1e-6 is flagged (e.g. "Z=3" = planar cap at z=3).
function r(x) { v = sprintf("%.4f", x); if (v == "-0.0000") v = "0.0000"; sub(/\.?0+$/, "", v); if (v == "-0" || v == "") v = "0"; return v }
function flat(a, b, name) { return ((b - a) < 1e-6 && (a - b) < 1e-6) ? (" " name "=" r(a)) : "" }
/^\$Entities/ { ins = 1; state = 0; next }
/^\$EndEntities/ { ins = 0; exit }
ins && state == 0 { np = $1; nc = $2; ns = $3; nv = $4; printf "counts: points %d curves %d surfaces %d volumes %d\n", np, nc, ns, nv; state = 1; k = 0; next }
ins && state == 1 {
  if (k < np) { printf "P%d (%s,%s,%s)\n", $1, r($2), r($3), r($4); k++; next }
  state = 2; k = 0
}
ins && state >= 2 {
  # curve/surface/volume line: tag minX minY minZ maxX maxY maxZ nphys phys... nb b...
  if (state == 2 && k >= nc) { state = 3; k = 0 }
  if (state == 3 && k >= ns) { state = 4; k = 0 }
  kind = (state == 2) ? "C" : (state == 3) ? "S" : "V"
  tag = $1; nphys = $8; i = 9 + nphys; nb = $i; list = ""
  for (j = 1; j <= nb; j++) list = list " " $(i + j)
  fl = flat($2, $5, "X") flat($3, $6, "Y") flat($4, $7, "Z")
  printf "%s%d bbox [%s,%s,%s]-[%s,%s,%s]%s  bnd(%d):%s\n", kind, tag, r($2), r($3), r($4), r($5), r($6), r($7), (fl == "" ? "" : "  flat:" fl), nb, list
  k++
}
