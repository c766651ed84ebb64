// pocket_hole_crossing.geo with the pocket turned by 0.4 rad about the vertical through (2.5, 2):
// its sides are off the box's axes and the circle crosses two of them. Sweep z, many_to_many.
// Regenerate: gmsh pocket_hole_rotated.geo -2 -format msh41 -save_all -clscale 1 -o pocket_hole_rotated.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Box(2) = {1.8, 1.3, 2, 1.4, 1.4, 1.1};
Rotate {{0, 0, 1}, {2.5, 2, 0}, 0.4} { Volume{2}; }
Cylinder(3) = {3.4, 2, -0.1, 0, 0, 1.1, 0.8};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
