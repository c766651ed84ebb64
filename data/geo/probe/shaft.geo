// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh shaft.geo -2 -format msh41 -save_all -clscale 1 -o shaft.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Cylinder(1) = {0,0,0, 0,0,2, 2};
Cylinder(2) = {0,0,2, 0,0,2, 1.4};
Cylinder(3) = {0,0,4, 0,0,1.5, 0.9};
BooleanUnion(4) = { Volume{1}; Delete; }{ Volume{2,3}; Delete; };
Cylinder(5) = {0,0,-0.1, 0,0,1.6, 0.5};
BooleanDifference(6) = { Volume{4}; Delete; }{ Volume{5}; Delete; };
