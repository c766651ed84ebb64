// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh boss_deep_pocket.geo -2 -format msh41 -save_all -clscale 1 -o boss_deep_pocket.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0,0,0, 6,4,1};
Box(2) = {2,1,1, 2.5,2,1};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Box(4) = {2.5,1.5,0.5, 1.5,1,1.6};
BooleanDifference(5) = { Volume{3}; Delete; }{ Volume{4}; Delete; };
