// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh stepped_bore.geo -2 -format msh41 -save_all -clscale 1 -o stepped_bore.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.25;
Cylinder(1) = {0,0,0, 0,0,2.4, 2.2};
Cylinder(2) = {0,0,-0.1, 0,0,2.6, 0.4};
Cylinder(3) = {0,0,0.8, 0,0,1.7, 0.8};
Cylinder(4) = {0,0,1.6, 0,0,0.9, 1.3};
BooleanDifference(5) = { Volume{1}; Delete; }{ Volume{2,3,4}; Delete; };
