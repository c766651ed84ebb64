// Box 6 x 4 x 3 with a countersunk blind hole from the top (a bore of r 0.6 from z 2 to 2.6 under a
// 77-degree countersink cone, r 0.6 at z 2.6 to 0.92 at the top; centre (2.6, 2)) and a straight
// blind hole from the bottom (centre (3.4, 2), r 0.8, depth 1): seen along z the bore's circle
// crosses the bottom hole's, and so does the cone's lower loop, the same circle: both walls give
// the same crossing points on the bottom hole's wall, which share one column there. Sweep z,
// many_to_many.
// Regenerate: gmsh countersunk_hole_crossing.geo -2 -format msh41 -save_all -clscale 1 -o countersunk_hole_crossing.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Cylinder(2) = {2.6, 2, 2, 0, 0, 1.1, 0.6};
Cone(3) = {2.6, 2, 2.6, 0, 0, 0.5, 0.6, 1.0};
Cylinder(4) = {3.4, 2, -0.1, 0, 0, 1.1, 0.8};
BooleanDifference(5) = { Volume{1}; Delete; }{ Volume{2, 3, 4}; Delete; };
