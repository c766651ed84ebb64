// A quarter of a thick tube (radii 1 and 1.3, height 2) whose outer cylinder is split by a
// staircase curve (a generator at 30 degrees up to z = 1, an arc to 60 degrees, a generator up to
// z = 2) into two L-shaped faces on the cylinder: a one-to-one (rotational) sweep with two curved
// submapped linking surfaces.
//   gmsh stair_sector.geo -2 -format msh41 -save_all -o stair_sector.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.15;
Cylinder(1) = {0, 0, 0, 0, 0, 2, 1.3, Pi/2};
Cylinder(2) = {0, 0, 0, 0, 0, 2, 1.0, Pi/2};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
R = 1.3; a = Pi/6; b = Pi/3;
Point(100) = {0, 0, 1};
Point(101) = {R*Cos(a), R*Sin(a), 0}; Point(102) = {R*Cos(a), R*Sin(a), 1};
Point(103) = {R*Cos(b), R*Sin(b), 1}; Point(104) = {R*Cos(b), R*Sin(b), 2};
Line(101) = {101, 102}; Circle(102) = {102, 100, 103}; Line(103) = {103, 104};
BooleanFragments{ Volume{3}; Delete; }{ Curve{101, 102, 103}; Delete; }
