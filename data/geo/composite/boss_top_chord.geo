// A plate [0,4]x[0,3]x[0,1] with a boss (centre (2,1.5), r 0.8, 1 high) whose top is split by a
// chord 0.996 r from its axis (a segment with 5.1-degree corners). Sweep z, many-to-one: the
// boss top is one composite cap (2 pieces; without it, a hexahedron inverts).
// Regenerate: gmsh boss_top_chord.geo -2 -format msh41 -save_all -clscale 1 -o boss_top_chord.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 4, 3, 1};
Cylinder(2) = {2.0, 1.5, 1, 0, 0, 1.0, 0.8};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
x = 0.8*Sqrt(1 - 0.996^2);
Point(100) = {2.0 - x, 1.5 + 0.8*0.996, 2};
Point(101) = {2.0 + x, 1.5 + 0.8*0.996, 2};
Line(100) = {100, 101};
BooleanFragments{ Volume{3}; Delete; }{ Curve{100}; Delete; }
