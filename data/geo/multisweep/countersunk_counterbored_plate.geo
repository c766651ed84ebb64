// Plate 4 x 3 x 1.5 with a countersunk through hole (centre (1.2,1.5), r 0.3, a 45-degree cone
// to r 0.61 at the top) and a through hole (centre (2.8,1.5), r 0.25) counterbored from the
// bottom (r 0.55, floor at z 0.5).
// Sweep z, many_to_many: {bottom, counterbore floor} against {top}, the countersink a tapered
// linking surface. The counterbore's wall runs between two caps facing the same way.
// Regenerate: gmsh countersunk_counterbored_plate.geo -2 -format msh41 -save_all -clscale 1 -o countersunk_counterbored_plate.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.25;
Box(1) = {0, 0, 0, 4, 3, 1.5};
Cylinder(2) = {1.2, 1.5, -0.1, 0, 0, 1.7, 0.3};
Cone(3) = {1.2, 1.5, 1.2, 0, 0, 0.31, 0.3, 0.61};
Cylinder(4) = {2.8, 1.5, -0.1, 0, 0, 1.7, 0.25};
Cylinder(5) = {2.8, 1.5, -0.1, 0, 0, 0.6, 0.55};
BooleanDifference(6) = { Volume{1}; Delete; }{ Volume{2, 3, 4, 5}; Delete; };
