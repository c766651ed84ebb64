// A benchmark part of our own for bench_detection: a 120 x 80 x 20 block with 12 through holes of
// three radii on a grid, two rounded slots and four blind holes from the top (one volume, a
// many-to-one sweep along z). Meshed to about 1 M triangles with
//   gmsh multi_hole_part.geo -2 -format msh41 -save_all -clscale 0.0198 -o multi_hole_part_1m.msh  (992 302 triangles, 52 MB)
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 120, 80, 20};
n = 2;
For i In {0:3}
  For j In {0:2}
    Cylinder(n) = {15 + 30 * i, 15 + 25 * j, -1, 0, 0, 22, 3 + (i + j) % 3 * 1.5};
    n = n + 1;
  EndFor
EndFor
// two slots: boxes with round ends
Box(n) = {20, 70, -1, 30, 5, 22}; n = n + 1;
Cylinder(n) = {20, 72.5, -1, 0, 0, 22, 2.5}; n = n + 1;
Cylinder(n) = {50, 72.5, -1, 0, 0, 22, 2.5}; n = n + 1;
Box(n) = {70, 70, -1, 30, 5, 22}; n = n + 1;
Cylinder(n) = {70, 72.5, -1, 0, 0, 22, 2.5}; n = n + 1;
Cylinder(n) = {100, 72.5, -1, 0, 0, 22, 2.5}; n = n + 1;
// blind holes from the top, 8 deep
For i In {0:3}
  Cylinder(n) = {30 + 30 * i - 15, 52, 12, 0, 0, 9, 2}; n = n + 1;
EndFor
BooleanDifference{ Volume{1}; Delete; }{ Volume{2:n-1}; Delete; }
