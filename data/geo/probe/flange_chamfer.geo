// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh flange_chamfer.geo -2 -format msh41 -save_all -clscale 1 -o flange_chamfer.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.35;
Cylinder(1) = {0,0,0, 0,0,0.8, 4};
Cylinder(2) = {0,0,0.8, 0,0,1.2, 2};
Cone(3) = {0,0,2.0, 0,0,0.3, 2,1.7};
BooleanUnion(4) = { Volume{1}; Delete; }{ Volume{2,3}; Delete; };
Cylinder(5) = {0,0,-0.1, 0,0,2.5, 1.0};
For i In {0:3}
  Cylinder(6+i) = {3*Cos(i*Pi/2+Pi/4), 3*Sin(i*Pi/2+Pi/4), -0.1, 0,0,1.0, 0.35};
EndFor
BooleanDifference(10) = { Volume{4}; Delete; }{ Volume{5:9}; Delete; };
