// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh eccentric.geo -2 -format msh41 -save_all -clscale 1 -o eccentric.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.25;
Cylinder(1) = {0,0,0, 0,0,2.5, 2};
Cylinder(2) = {0.5,0.3,-0.1, 0,0,1.1, 0.9};
Cylinder(3) = {0,0,1.5, 0,0,1.1, 0.4};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2,3}; Delete; };
