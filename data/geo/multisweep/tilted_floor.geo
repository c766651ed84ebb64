// A plate [0,5]x[0,3] with two cylindrical bosses (centres (1.4,1.5) and (3.6,1.5), r 0.6, flat tops
// at z 3.6); the plate's top is z 2.6, its bottom is cut by a plane tilted 35 degrees about the x
// axis (z = tan(35 deg) (1.5 - y) + 1.0: the plate is 0.55 thick at y 0, 2.65 at y 3). Sweep z,
// many_to_one: {two boss tops, plate top (a face with two holes)} -> the tilted bottom. The boss
// circles are imprinted on the tilted bottom along the sweep: three one-to-one pieces.
// Regenerate: gmsh tilted_floor.geo -2 -format msh41 -save_all -clscale 1 -o tilted_floor.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, -1, 5, 3, 3.6};
Cylinder(2) = {1.4, 1.5, 2.6, 0, 0, 1, 0.6};
Cylinder(3) = {3.6, 1.5, 2.6, 0, 0, 1, 0.6};
BooleanUnion(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
Box(5) = {-5, -5, -10, 15, 13, 11};
Rotate{ {1, 0, 0}, {0, 1.5, 1.0}, -35 * Pi / 180 } { Volume{5}; }
BooleanDifference(6) = { Volume{4}; Delete; }{ Volume{5}; Delete; };
