// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh pocket_flush_boss.geo -2 -format msh41 -save_all -clscale 1 -o pocket_flush_boss.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0,0,0, 6,4,1.5};
Box(2) = {1,1,0.6, 4,2,1};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Cylinder(4) = {3,2,0.6, 0,0,0.9, 0.5};
BooleanUnion(5) = { Volume{3}; Delete; }{ Volume{4}; Delete; };
