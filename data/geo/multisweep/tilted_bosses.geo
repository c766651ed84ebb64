// A plate [0,5]x[0,3]x[0,1] with two cylindrical bosses (centres (1.4,1.5) and (3.6,1.5), r 0.6)
// whose tops are cut by one plane tilted 35 degrees about the y axis (z = 2.8 + tan(35 deg) (x - 2.5)).
// Sweep z, many_to_one: {two tilted boss tops (ellipses), plate top (a face with two holes)} -> plate
// bottom. The boss circles are imprinted on the bottom: three one-to-one pieces.
// Regenerate: gmsh tilted_bosses.geo -2 -format msh41 -save_all -clscale 1 -o tilted_bosses.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 5, 3, 1};
Cylinder(2) = {1.4, 1.5, 1, 0, 0, 3.5, 0.6};
Cylinder(3) = {3.6, 1.5, 1, 0, 0, 3.5, 0.6};
BooleanUnion(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
Box(5) = {-5, -5, 2.8, 15, 13, 10};
Rotate{ {0, 1, 0}, {2.5, 0, 2.8}, -35 * Pi / 180 } { Volume{5}; }
BooleanDifference(6) = { Volume{4}; Delete; }{ Volume{5}; Delete; };
