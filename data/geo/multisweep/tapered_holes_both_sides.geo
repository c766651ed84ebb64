// Box 6 x 4 x 3 with two tapered blind holes whose outlines cross seen along z: one from the top
// (centre (2.6, 2), r 0.5 at its floor z 2, 0.86 at the top) and one from the bottom (centre
// (3.4, 2), r 0.9 at the bottom, 0.6 at its floor z 1). Sweep z, many_to_many: the crossing points
// are taken on the two floors' loops, which see each other straight along the sweep.
// Regenerate: gmsh tapered_holes_both_sides.geo -2 -format msh41 -save_all -clscale 1 -o tapered_holes_both_sides.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Cone(2) = {2.6, 2, 2, 0, 0, 1.1, 0.5, 0.9};
Cone(3) = {3.4, 2, -0.1, 0, 0, 1.1, 0.93, 0.6};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
