// Box 6 x 4 x 3 with a pocket from the top ([1.5, 3.0] x [1.0, 2.6], depth 1) and a slot from the
// bottom ([3.05, 5.0] x [1.0, 2.6], depth 1.2) of the same extent across: seen along z the slot's
// side x = 3.05 runs 0.05 beside the pocket's side x = 3.0 from end to end (a thin rib in plan).
// Sweep z, many_to_many: the two sides get equal counts and the gap one row of quads.
// Regenerate: gmsh slot_beside_pocket_rib.geo -2 -format msh41 -save_all -clscale 1 -o slot_beside_pocket_rib.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Box(2) = {1.5, 1.0, 2, 1.5, 1.6, 1.1};
Box(3) = {3.05, 1.0, -0.1, 1.95, 1.6, 1.3};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
