// countersunk_from_below_crossing_hole: box 6 x 4 x 3 with a countersunk hole from the bottom (a
// cone frustum r 1.0 at the bottom face to 0.6 at z 0.5, then a bore r 0.6 up to z 1.0, centre
// (2.6, 2)) and a blind hole from the top (centre (3.4, 2), r 0.8, from z 2): seen along z the
// top hole's circle crosses the bore's, and the cone's upper loop is the bore's lower one, the
// same circle. The cone and the bore are stacked on that loop: one outline, not two that cross;
// the bore takes the cone's columns at the crossing points. Sweep z, many_to_many.
// Regenerate: gmsh countersunk_from_below_crossing_hole.geo -2 -format msh41 -save_all -clscale 1 -o countersunk_from_below_crossing_hole.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Cone(2) = {2.6, 2, -0.1, 0, 0, 0.6, 1.0, 0.6};
Cylinder(3) = {2.6, 2, 0.4, 0, 0, 0.6, 0.6};
Cylinder(4) = {3.4, 2, 2, 0, 0, 1.1, 0.8};
BooleanDifference(5) = { Volume{1}; Delete; }{ Volume{2, 3, 4}; Delete; };
