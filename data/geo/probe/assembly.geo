// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh assembly.geo -2 -format msh41 -save_all -clscale 1 -o assembly.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0,0,0, 5,4,1};
Cylinder(2) = {2.5,2,1, 0,0,1.2, 0.8};
Cylinder(3) = {1,1,-0.1, 0,0,1.2, 0.3};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{3}; Delete; };
BooleanFragments{ Volume{4}; Delete; }{ Volume{2}; Delete; }
