// A disk (r 3, height 1) with a through hole (r 0.5 at the centre) and two bosses on its top of
// different heights (r 0.6 at (1.6,0) height 0.8; r 0.5 at (-1.4,0.6) height 1.5), and a blind
// hole (r 0.4 at (0,-1.8), depth 0.5) from the bottom.
// Sweep z, many_to_many: {boss tops, disk top} -> {disk bottom, blind-hole ceiling}.
// Regenerate: gmsh two_bosses_through_hole.geo -2 -format msh41 -save_all -clscale 1 -o two_bosses_through_hole.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Cylinder(1) = {0, 0, 0, 0, 0, 1, 3};
Cylinder(2) = {1.6, 0, 1, 0, 0, 0.8, 0.6};
Cylinder(3) = {-1.4, 0.6, 1, 0, 0, 1.5, 0.5};
BooleanUnion(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
Cylinder(5) = {0, 0, -0.1, 0, 0, 1.2, 0.5};
Cylinder(6) = {0, -1.8, -0.1, 0, 0, 0.6, 0.4};
BooleanDifference(7) = { Volume{4}; Delete; }{ Volume{5, 6}; Delete; };
