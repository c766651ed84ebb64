// A box 3 x 1 x 2 whose face y = 0 is split by a staircase curve (up at x = 1, across at z = 1,
// up at x = 2) into two L-shaped faces: a one-to-one sweep (along x) whose two submapped linking
// surfaces are planar L's, and whose columns pass from one to the other at the staircase.
//   gmsh stair_box.geo -2 -format msh41 -save_all -o stair_box.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.25;
Box(1) = {0, 0, 0, 3, 1, 2};
Point(101) = {1, 0, 0}; Point(102) = {1, 0, 1}; Point(103) = {2, 0, 1}; Point(104) = {2, 0, 2};
Line(101) = {101, 102}; Line(102) = {102, 103}; Line(103) = {103, 104};
BooleanFragments{ Volume{1}; Delete; }{ Curve{101, 102, 103}; Delete; }
