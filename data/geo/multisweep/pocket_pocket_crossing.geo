// Box 6 x 4 x 3 with a square pocket from the top ([1.8,3.2] x [1.3,2.7], depth 1) and a
// rectangular one from the bottom ([2.6,4.2] x [0.9,2.4], depth 1): seen along z the outlines cross
// at two points, (2.6, 1.3) and (3.2, 2.4), each on a side of both pockets (mapped walls on both
// sides). Sweep z, many_to_many; four pieces (outside, each pocket only, both).
// Regenerate: gmsh pocket_pocket_crossing.geo -2 -format msh41 -save_all -clscale 1 -o pocket_pocket_crossing.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Box(2) = {1.8, 1.3, 2, 1.4, 1.4, 1.1};
Box(3) = {2.6, 0.9, -0.1, 1.6, 1.5, 1.1};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
