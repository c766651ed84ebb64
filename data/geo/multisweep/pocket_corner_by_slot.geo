// Box 6 x 4 x 3 with a square pocket from the top ([1.5, 3.0] x [1.0, 2.5], depth 1) and a slot
// from the bottom ([3.02, 5.0] x [1.8, 2.6], depth 1): seen along z the slot's side x = 3.02 passes
// 0.02 from the pocket's side x = 3.0 and the slot's corner (3.02, 1.8) 0.02 from it, without
// crossing. Sweep z, many_to_many: mapped walls only; a column of the pocket's side is put
// nearest the slot's corner, one of the slot's side nearest the pocket's corner (3.0, 2.5); the
// stretches between get equal counts and the strip 0.02 wide between the two sides one row of
// quads between facing nodes (min about 0.7; 0.05 while the strip was paved).
// Regenerate: gmsh pocket_corner_by_slot.geo -2 -format msh41 -save_all -clscale 1 -o pocket_corner_by_slot.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Box(2) = {1.5, 1.0, 2, 1.5, 1.5, 1.1};
Box(3) = {3.02, 1.8, -0.1, 1.98, 0.8, 1.1};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
