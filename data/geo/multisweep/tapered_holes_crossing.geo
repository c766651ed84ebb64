// Box 6 x 4 x 3 with a tapered blind hole from the top (a cone frustum, centre (2.6,2), r 0.5 at its
// floor z 2, 0.86 at the top) and a straight one from the bottom (centre (3.4,2), r 0.8, depth 1):
// seen along z the outlines cross, and the tapered wall's crossing points move from layer to layer.
// Sweep z, many_to_many: the crossing points are taken on the tapered wall's floor loop, which the
// straight hole's imprint reaches straight along the sweep (doc/multisweep.md, "Crossing tapered
// walls").
// Regenerate: gmsh tapered_holes_crossing.geo -2 -format msh41 -save_all -clscale 1 -o tapered_holes_crossing.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Cone(2) = {2.6, 2, 2, 0, 0, 1.1, 0.5, 0.9};
Cylinder(3) = {3.4, 2, -0.1, 0, 0, 1.1, 0.8};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
