// A block [0,5]x[0,2]x[0,1.5] with a blind hole from below (centre (1.5,1), r 0.45, 0.6 deep);
// its top split from (0,2) to (5,1.75) (a 2.9-degree sliver) and its bottom from (5,0) to (0,0.3)
// (3.4 degrees). Sweep z, many-to-many: a composite source and a composite target.
// Regenerate: gmsh both_sides_slivers.geo -2 -format msh41 -save_all -clscale 1 -o both_sides_slivers.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.25;
Box(1) = {0, 0, 0, 5, 2, 1.5};
Cylinder(2) = {1.5, 1, 0, 0, 0, 0.6, 0.45};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Point(100) = {0, 2, 1.5}; Point(101) = {5, 1.75, 1.5};
Line(100) = {100, 101};
Point(102) = {5, 0, 0}; Point(103) = {0, 0.3, 0};
Line(101) = {102, 103};
BooleanFragments{ Volume{3}; Delete; }{ Curve{100, 101}; Delete; }
