// Plate 6 x 4 x 0.8 with a boss (centre (4,2), r 1, to z 2) bored through (r 0.35) and
// counterbored from the top (r 0.65, floor at z 1.4), and a through slot (1.6 x 1 with round
// ends) at (0.8..2.4, 2).
// Sweep z, many_to_one: {plate top, boss top, counterbore floor} -> the bottom. The boss top and
// the counterbore floor are flat annuli (periodic): meshed by the imprinting, their circles keep
// counts of their own (the boss's rim its goal, not the bore's 6).
// Regenerate: gmsh boss_counterbore_slot.geo -2 -format msh41 -save_all -clscale 1 -o boss_counterbore_slot.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 0.8};
Cylinder(2) = {4, 2, 0.8, 0, 0, 1.2, 1.0};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Cylinder(4) = {4, 2, -0.1, 0, 0, 2.2, 0.35};
Cylinder(5) = {4, 2, 1.4, 0, 0, 0.7, 0.65};
Box(6) = {0.8, 1.5, -0.1, 1.6, 1.0, 1.0};
Cylinder(7) = {0.8, 2, -0.1, 0, 0, 1.0, 0.5};
Cylinder(8) = {2.4, 2, -0.1, 0, 0, 1.0, 0.5};
BooleanDifference(9) = { Volume{3}; Delete; }{ Volume{4:8}; Delete; };
