// pocket_corner_by_slot turned by 30 degrees about z (the box too): the slot's side passes 0.03
// beside the pocket's side over 0.6 at 30 degrees to the axes.
// Regenerate: gmsh rotated_slot_by_pocket.geo -2 -format msh41 -save_all -clscale 1 -o rotated_slot_by_pocket.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Box(2) = {1.5, 1.0, 2, 1.5, 1.5, 1.1};
Box(3) = {3.03, 1.9, -0.1, 1.97, 0.8, 1.1};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
Rotate {{0, 0, 1}, {3, 2, 0}, Pi / 6} { Volume{4}; }
