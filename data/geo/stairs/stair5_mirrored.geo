// Staircase of 5 steps rising towards -x (the mirror of stair3's orientation), extruded over y
// in [0,3], with a blind hole (radius 0.3, depth 0.6) in the lowest tread (z=1) and a through
// hole (radius 0.3) in the fourth tread (z=4). Steps: x in [-10,0] up to z=1, [-8,0] to z=2,
// [-6,0] to z=3, [-4,0] to z=4, [-2,0] to z=5, all anchored at x=0.
// Sweep z, many_to_one: sources = the five treads and the blind-hole floor z=0.4; target = bottom.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.4;
Box(1) = {-10, 0, 0, 10, 3, 1};
Box(2) = {-8, 0, 1, 8, 3, 1};
Box(3) = {-6, 0, 2, 6, 3, 1};
Box(4) = {-4, 0, 3, 4, 3, 1};
Box(5) = {-2, 0, 4, 2, 3, 1};
BooleanUnion(6) = { Volume{1}; Delete; }{ Volume{2, 3, 4, 5}; Delete; };
Cylinder(7) = {-9, 1.5, 0.4, 0, 0, 2, 0.3};
Cylinder(8) = {-3, 1.5, -1, 0, 0, 6, 0.3};
BooleanDifference(9) = { Volume{6}; Delete; }{ Volume{7, 8}; Delete; };
