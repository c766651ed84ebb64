// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh hole_under_boss.geo -2 -format msh41 -save_all -clscale 1 -o hole_under_boss.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0,0,0, 5,4,1};
Cylinder(2) = {2.5,2,1, 0,0,1, 1.0};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Cylinder(4) = {2.5,2,-0.1, 0,0,1.6, 0.5};
BooleanDifference(5) = { Volume{3}; Delete; }{ Volume{4}; Delete; };
