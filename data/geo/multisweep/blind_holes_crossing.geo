// Box 6 x 4 x 3 with a blind hole from the top (centre (2.6,2), r 0.8, depth 1) and one from the
// bottom (centre (3.4,2), r 0.8, depth 1): seen along z the two circles cross.
// Sweep z, many_to_many; the imprints of the two holes cross each other at two points, where both
// walls get a column: 4 pieces (outside, each hole only, both), see doc/multisweep.md step 3.
// Regenerate: gmsh blind_holes_crossing.geo -2 -format msh41 -save_all -clscale 1 -o blind_holes_crossing.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Cylinder(2) = {2.6, 2, 2, 0, 0, 1.1, 0.8};
Cylinder(3) = {3.4, 2, -0.1, 0, 0, 1.1, 0.8};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
