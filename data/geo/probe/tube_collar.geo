// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh tube_collar.geo -2 -format msh41 -save_all -clscale 1 -o tube_collar.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Cylinder(1) = {0,0,0, 0,0,4, 1.2};
Cylinder(2) = {0,0,1.5, 0,0,0.6, 2.2};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Cylinder(4) = {0,0,-0.1, 0,0,4.2, 0.8};
BooleanDifference(5) = { Volume{3}; Delete; }{ Volume{4}; Delete; };
