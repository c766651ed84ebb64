// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh rib_hole.geo -2 -format msh41 -save_all -clscale 1 -o rib_hole.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0,0,0, 6,4,0.8};
Box(2) = {0.5,1.6,0.8, 5,0.8,1.2};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Cylinder(4) = {3,2,1.0, 0,0,1.1, 0.25};
Cylinder(5) = {1.2,0.8,-0.1, 0,0,1.0, 0.3};
BooleanDifference(6) = { Volume{3}; Delete; }{ Volume{4,5}; Delete; };
