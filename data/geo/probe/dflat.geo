// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh dflat.geo -2 -format msh41 -save_all -clscale 1 -o dflat.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.25;
Cylinder(1) = {0,0,0, 0,0,2, 1.5};
Box(2) = {1.1,-2,-0.1, 1,4,2.2};
Cylinder(3) = {-0.3,0,1.2, 0,0,0.9, 0.5};
Cylinder(4) = {0.2,0.4,-0.1, 0,0,0.7, 0.35};
BooleanDifference(5) = { Volume{1}; Delete; }{ Volume{2,3,4}; Delete; };
