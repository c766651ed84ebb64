// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh obround_boss.geo -2 -format msh41 -save_all -clscale 1 -o obround_boss.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0,0,0, 6,4,1};
Box(2) = {2,1.4,1, 2,1.2,1};
Cylinder(3) = {2,2,1, 0,0,1, 0.6};
Cylinder(4) = {4,2,1, 0,0,1, 0.6};
BooleanUnion(5) = { Volume{1}; Delete; }{ Volume{2,3,4}; Delete; };
Cylinder(6) = {3,2,1.3, 0,0,0.8, 0.35};
Cylinder(7) = {0.8,0.8,-0.1, 0,0,0.7, 0.3};
BooleanDifference(8) = { Volume{5}; Delete; }{ Volume{6,7}; Delete; };
