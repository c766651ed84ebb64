// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh pockets_boss.geo -2 -format msh41 -save_all -clscale 1 -o pockets_boss.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0,0,0, 6,4,2};
Box(2) = {0.5,0.5,1.2, 2.5,3,1};
Box(3) = {3.0,0.8,0.8, 2.4,2.4,1.4};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2,3}; Delete; };
Cylinder(5) = {4.2,2,0.8, 0,0,0.7, 0.5};
BooleanUnion(6) = { Volume{4}; Delete; }{ Volume{5}; Delete; };
