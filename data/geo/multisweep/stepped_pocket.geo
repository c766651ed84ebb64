// Three stacked boxes [0,6]x[0,4]x[0,1], [1,5]x[0.5,3.5]x[1,2], [2,4]x[1,3]x[2,3] in one volume,
// with a rectangular pocket [5.2,5.8]x[1,3] of depth 0.5 in the exposed top of the lowest level
// and a blind round hole (centre (3,2), r 0.4, depth 0.6) from the top.
// Sweep z, many_to_one: five caps facing up on five levels (3, 2, 1, 0.5 and 2.4) -> the bottom.
// Regenerate: gmsh stepped_pocket.geo -2 -format msh41 -save_all -clscale 1 -o stepped_pocket.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 1};
Box(2) = {1, 0.5, 1, 4, 3, 1};
Box(3) = {2, 1, 2, 2, 2, 1};
BooleanUnion(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
Box(5) = {5.2, 1, 0.5, 0.6, 2, 0.6};
Cylinder(6) = {3, 2, 2.4, 0, 0, 0.7, 0.4};
BooleanDifference(7) = { Volume{4}; Delete; }{ Volume{5, 6}; Delete; };
