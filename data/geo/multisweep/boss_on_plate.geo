// A plate [0,4]x[0,3]x[0,1] with a cylindrical boss (centre (2.4,1.5), r 0.7) standing 1.2 on it.
// Sweep z, many_to_one: {boss top, plate top (an annulus-like face with a hole)} -> plate bottom.
// The boss's circle is imprinted on the bottom: two one-to-one pieces.
// Regenerate: gmsh boss_on_plate.geo -2 -format msh41 -save_all -clscale 1 -o boss_on_plate.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 4, 3, 1};
Cylinder(2) = {2.4, 1.5, 1, 0, 0, 1.2, 0.7};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
