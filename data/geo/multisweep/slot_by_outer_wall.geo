// Box 6 x 4 x 3 with a slot from the bottom ([2.0, 5.96] x [1.0, 3.0], depth 1.5) whose side
// x = 5.96 is 0.04 from the block's side x = 6, and a pocket from the top ([1.0, 3.0] x
// [1.5, 2.5], depth 1): a thin outer wall over the slot.
// Sweep z, many_to_many: the slot's side and the block's side face each other across the wall.
// Regenerate: gmsh slot_by_outer_wall.geo -2 -format msh41 -save_all -clscale 1 -o slot_by_outer_wall.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Box(2) = {2.0, 1.0, -0.1, 3.96, 2.0, 1.6};
Box(3) = {1.0, 1.5, 2, 2.0, 1.0, 1.1};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
