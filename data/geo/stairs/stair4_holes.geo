// Staircase of 4 steps (profile in x-z, extruded over y in [0,4]) with a through hole (radius
// 0.4) from the second tread (z=2) down to the bottom, and a blind square pocket (0.8 x 0.8,
// depth 0.5) in the third tread (z=3). Steps [0,8]x[0,1], [0,6]x[0,2], [0,4]x[0,3], [0,2]x[0,4].
// Sweep z, many_to_one: sources = treads z=1,2,3,4 and the pocket floor z=2.5; target = bottom.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.4;
Box(1) = {0, 0, 0, 8, 4, 1};
Box(2) = {0, 0, 1, 6, 4, 1};
Box(3) = {0, 0, 2, 4, 4, 1};
Box(4) = {0, 0, 3, 2, 4, 1};
BooleanUnion(5) = { Volume{1}; Delete; }{ Volume{2, 3, 4}; Delete; };
Cylinder(6) = {5, 2, -1, 0, 0, 4, 0.4};
Box(7) = {2.6, 1.6, 2.5, 0.8, 0.8, 1};
BooleanDifference(8) = { Volume{5}; Delete; }{ Volume{6, 7}; Delete; };
