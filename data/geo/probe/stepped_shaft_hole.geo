// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh stepped_shaft_hole.geo -2 -format msh41 -save_all -clscale 1 -o stepped_shaft_hole.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Cylinder(1) = {0,0,0, 0,0,1.5, 2};
Cylinder(2) = {0,0,1.5, 0,0,1.5, 1.3};
Cylinder(3) = {0,0,3.0, 0,0,1.0, 0.8};
BooleanUnion(4) = { Volume{1}; Delete; }{ Volume{2,3}; Delete; };
Cylinder(5) = {0,0,-0.1, 0,0,2.6, 0.5};
Cylinder(6) = {1.5,0,-0.1, 0,0,0.8, 0.25};
BooleanDifference(7) = { Volume{4}; Delete; }{ Volume{5,6}; Delete; };
