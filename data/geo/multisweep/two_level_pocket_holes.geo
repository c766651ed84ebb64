// Box 5 x 5 x 2 with a pocket [1,4]^2 of depth 0.8 and a deeper pocket [1.8,3.2]^2 (floor at
// z 0.6) in its floor; a through hole (r 0.2) at (0.5,0.5), a blind hole from the bottom (r 0.25,
// depth 0.9) at (4.5,4.5) under the rim and one (r 0.4, depth 0.4) under the deeper pocket.
// Sweep z, many_to_many: {top, both pocket floors} against {bottom, both holes' ceilings}. The
// step between the two floors is a wall between two caps facing the same way.
// Regenerate: gmsh two_level_pocket_holes.geo -2 -format msh41 -save_all -clscale 1 -o two_level_pocket_holes.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 5, 5, 2};
Box(2) = {1, 1, 1.2, 3, 3, 1};
Box(3) = {1.8, 1.8, 0.6, 1.4, 1.4, 1};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
Cylinder(5) = {0.5, 0.5, -0.1, 0, 0, 2.2, 0.2};
Cylinder(6) = {4.5, 4.5, -0.1, 0, 0, 1.0, 0.25};
Cylinder(7) = {2.5, 2.5, -0.1, 0, 0, 0.5, 0.4};
BooleanDifference(8) = { Volume{4}; Delete; }{ Volume{5, 6, 7}; Delete; };
