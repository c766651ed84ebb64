// sliver_split_block with its split line made of two curves: (0,2,1) to (2,1.9,1) to (4,1.8,1),
// one straight line with a point in its middle. Only the first curve has the sliver's corner
// (2.86 degrees at (0,2,1)); the second, flat like it, is dropped with it in the composite.
// Regenerate: gmsh sliver_split_polyline.geo -2 -format msh41 -save_all -clscale 1 -o sliver_split_polyline.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.25;
Box(1) = {0, 0, 0, 4, 2, 1};
Point(100) = {0, 2, 1};
Point(101) = {2, 1.9, 1};
Point(102) = {4, 1.8, 1};
Line(100) = {100, 101};
Line(101) = {101, 102};
BooleanFragments{ Volume{1}; Delete; }{ Curve{100, 101}; Delete; }
