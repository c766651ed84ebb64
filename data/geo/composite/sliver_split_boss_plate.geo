// A plate [0,4]x[0,3]x[0,1] with a cylindrical boss (centre (2.4,1.5), r 0.7, 1.2 high) and a
// blind hole from below (centre (0.9,1.5), r 0.4, 0.5 deep); the plate's top face is split by a
// line from (0,3,1) to (4,2.75,1), a sliver with a 3.6-degree corner at (0,3,1). Sweep z, a
// many-to-many volume: the sliver is meshed with the plate top as one composite cap.
// Regenerate: gmsh sliver_split_boss_plate.geo -2 -format msh41 -save_all -clscale 1 -o sliver_split_boss_plate.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 4, 3, 1};
Cylinder(2) = {2.4, 1.5, 1, 0, 0, 1.2, 0.7};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Cylinder(4) = {0.9, 1.5, 0, 0, 0, 0.5, 0.4};
BooleanDifference(5) = { Volume{3}; Delete; }{ Volume{4}; Delete; };
Point(100) = {0, 3, 1};
Point(101) = {4, 2.75, 1};
Line(100) = {100, 101};
BooleanFragments{ Volume{5}; Delete; }{ Curve{100}; Delete; }
