// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh flange.geo -2 -format msh41 -save_all -clscale 1 -o flange.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.4;
Cylinder(1) = {0,0,0, 0,0,1, 5};
Cylinder(2) = {0,0,0.5, 0,0,2.5, 2.5};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Cylinder(10) = {0,0,-0.1, 0,0,3.2, 1.5};
For i In {0:5}
  Cylinder(11+i) = {3.8*Cos(i*Pi/3), 3.8*Sin(i*Pi/3), -0.1, 0,0,1.2, 0.4};
EndFor
BooleanDifference(20) = { Volume{3}; Delete; }{ Volume{10:16}; Delete; };
