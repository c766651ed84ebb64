// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh gear.geo -2 -format msh41 -save_all -clscale 1 -o gear.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Cylinder(1) = {0,0,0, 0,0,0.8, 3};
For i In {0:7}
  Box(2+i) = {2.8,-0.3,0, 0.7,0.6,0.8};
  Rotate {{0,0,1},{0,0,0}, i*Pi/4} { Volume{2+i}; }
EndFor
Cylinder(10) = {0,0,0.8, 0,0,0.7, 1.3};
BooleanUnion(11) = { Volume{1}; Delete; }{ Volume{2:10}; Delete; };
Cylinder(12) = {0,0,-0.1, 0,0,1.7, 0.6};
BooleanDifference(13) = { Volume{11}; Delete; }{ Volume{12}; Delete; };
