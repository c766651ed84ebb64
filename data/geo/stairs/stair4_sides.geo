// A 4-level block stepped on two sides (a corner staircase): levels [0,8]x[0,8]x[0,1],
// [0,6]x[0,6]x[1,2], [0,4]x[0,4]x[2,3], [0,2]x[0,2]x[3,4], so the faces x=0 and y=0 are
// staircase polygons spanning all four levels and the treads are L-shaped. A through hole
// (radius 0.3) in tread 2 at (5,1) and a blind pocket (0.6 x 0.6, depth 0.5) in tread 3.
// Sweep z, many_to_one: sources = the four treads and the pocket floor; target = bottom z=0.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.5;
Box(1) = {0, 0, 0, 8, 8, 1};
Box(2) = {0, 0, 1, 6, 6, 1};
Box(3) = {0, 0, 2, 4, 4, 1};
Box(4) = {0, 0, 3, 2, 2, 1};
BooleanUnion(5) = { Volume{1}; Delete; }{ Volume{2, 3, 4}; Delete; };
Cylinder(6) = {5, 1, -1, 0, 0, 4, 0.3};
Box(7) = {3.0, 0.7, 2.5, 0.6, 0.6, 1};
BooleanDifference(8) = { Volume{5}; Delete; }{ Volume{6, 7}; Delete; };
