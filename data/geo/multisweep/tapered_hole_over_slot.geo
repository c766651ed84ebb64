// Box 6 x 4 x 3 with a tapered blind hole from the top (a cone frustum, centre (2.6, 2), r 0.5 at
// its floor z 2, 0.85 at the top) over a straight slot from the bottom ([2.7, 4.6] x [1.6, 2.4],
// depth 1): seen along z the hole's floor circle crosses the slot's two long sides. Sweep z,
// many_to_many: the crossing points are taken on the tapered wall's floor loop, the one the
// slot's imprint reaches straight along the sweep.
// Regenerate: gmsh tapered_hole_over_slot.geo -2 -format msh41 -save_all -clscale 1 -o tapered_hole_over_slot.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Cone(2) = {2.6, 2, 2, 0, 0, 1.1, 0.5, 0.885};
Box(3) = {2.7, 1.6, -0.1, 1.9, 0.8, 1.1};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
