// The staircase of stair3 upside down: steps hang downwards (z in [0,3], the flat face is the
// top z=3), plus a through hole (radius 0.4) in the middle step and a blind square pocket
// (0.8 x 0.8, depth 0.4) from the lowest tread (z=0) upwards.
// Sweep z, many_to_one: sources = the treads z=0, z=1, z=2 and the pocket ceiling z=0.4
// (all facing -z); target = the top z=3.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.4;
Box(1) = {0, 0, 2, 6, 4, 1};
Box(2) = {0, 0, 1, 4, 4, 1};
Box(3) = {0, 0, 0, 2, 4, 1};
BooleanUnion(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
Cylinder(5) = {3, 2, -1, 0, 0, 5, 0.4};
Box(6) = {0.6, 1.6, -1, 0.8, 0.8, 1.4};
BooleanDifference(7) = { Volume{4}; Delete; }{ Volume{5, 6}; Delete; };
