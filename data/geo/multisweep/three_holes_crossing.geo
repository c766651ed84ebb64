// Box 6 x 4 x 3 with two blind holes from the top (centres (2,2) and (4,2), r 0.7, depth 1) and one
// from the bottom (centre (3,2), r 0.8, depth 1.2): seen along z the bottom hole's circle crosses
// each top hole's circle at two points (six faces in the arrangement: outside, each top hole only,
// the bottom hole only, and the two lenses where a top hole is over the bottom hole).
// Sweep z, many_to_many; meshed with a column of both walls at each of the four crossing points.
// Regenerate: gmsh three_holes_crossing.geo -2 -format msh41 -save_all -clscale 1 -o three_holes_crossing.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Cylinder(2) = {2, 2, 2, 0, 0, 1.1, 0.7};
Cylinder(3) = {4, 2, 2, 0, 0, 1.1, 0.7};
Cylinder(4) = {3, 2, -0.1, 0, 0, 1.3, 0.8};
BooleanDifference(5) = { Volume{1}; Delete; }{ Volume{2, 3, 4}; Delete; };
