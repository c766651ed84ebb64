// 2-D profile: rectangle 6 x 4 with its two corners at x=6 filleted (r 1),
// two circular holes (r 0.5 at (1.5,2), r 0.7 at (4,2)); extruded by 2 along z.
// Sweep z one_to_one: source = bottom profile face (z=0), target = top face (z=2).
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.45;
Rectangle(1) = {0, 0, 0, 6, 4, 0};
// fillet corners (6,0) and (6,4): cut the corner squares, add quarter disks
Rectangle(2) = {5, 0, 0, 1, 1, 0};
Rectangle(3) = {5, 3, 0, 1, 1, 0};
Disk(4) = {5, 1, 0, 1, 1};
Disk(5) = {5, 3, 0, 1, 1};
BooleanDifference(6) = { Surface{1}; Delete; }{ Surface{2, 3}; Delete; };
BooleanUnion(7) = { Surface{6}; Delete; }{ Surface{4, 5}; Delete; };
Disk(8) = {1.5, 2, 0, 0.5, 0.5};
Disk(9) = {4, 2, 0, 0.7, 0.7};
BooleanDifference(10) = { Surface{7}; Delete; }{ Surface{8, 9}; Delete; };
Extrude {0, 0, 2} { Surface{10}; }
