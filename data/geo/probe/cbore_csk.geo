// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh cbore_csk.geo -2 -format msh41 -save_all -clscale 1 -o cbore_csk.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.2;
Box(1) = {0,0,0, 3,3,1.2};
Cylinder(2) = {1.5,1.5,-0.1, 0,0,1.4, 0.3};
Cylinder(3) = {1.5,1.5,0.8, 0,0,0.5, 0.6};
Cone(4) = {1.5,1.5,-0.001, 0,0,0.251, 0.55,0.3};
BooleanDifference(5) = { Volume{1}; Delete; }{ Volume{2,3,4}; Delete; };
