// A cylinder (r 1, height 1) whose top disc is split by a chord 0.995 from the axis: a circular
// segment with 5.7-degree corners. Sweep z: the top's two faces are sources; as one composite
// source it is a one-to-one sweep.
// Regenerate: gmsh cyl_chord_sliver.geo -2 -format msh41 -save_all -clscale 1 -o cyl_chord_sliver.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.15;
Cylinder(1) = {0, 0, 0, 0, 0, 1, 1};
x = Sqrt(1 - 0.995^2);
Point(100) = {-x, 0.995, 1};
Point(101) = {x, 0.995, 1};
Line(100) = {100, 101};
BooleanFragments{ Volume{1}; Delete; }{ Curve{100}; Delete; }
