// A block [0,4]x[0,2]x[0,1] whose top face is split by a line from the corner (0,2,1) to
// (4,1.8,1): a sliver triangle with a 2.86-degree corner at (0,2,1), as a Boolean or a slicing
// plane leaves it in CAD. Sweep z: the two top faces are sources, the bottom the target; meshed
// as one composite source (the sliver and the rest of the top) it is a one-to-one sweep.
// Regenerate: gmsh sliver_split_block.geo -2 -format msh41 -save_all -clscale 1 -o sliver_split_block.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.25;
Box(1) = {0, 0, 0, 4, 2, 1};
Point(100) = {0, 2, 1};
Point(101) = {4, 1.8, 1};
Line(100) = {100, 101};
BooleanFragments{ Volume{1}; Delete; }{ Curve{100}; Delete; }
