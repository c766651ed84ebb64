// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh hex_holes.geo -2 -format msh41 -save_all -clscale 1 -o hex_holes.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.25;
Point(1)={2,0,0}; Point(2)={1,1.7320508,0}; Point(3)={-1,1.7320508,0}; Point(4)={-2,0,0}; Point(5)={-1,-1.7320508,0}; Point(6)={1,-1.7320508,0};
Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,4}; Line(4)={4,5}; Line(5)={5,6}; Line(6)={6,1};
Curve Loop(1)={1:6}; Plane Surface(1)={1};
Extrude{0,0,1.2}{ Surface{1}; }
For i In {0:5}
  Cylinder(10+i) = {1.3*Cos(i*Pi/3), 1.3*Sin(i*Pi/3), -0.1, 0,0,1.4, 0.2};
EndFor
Cylinder(20) = {0,0,-0.1, 0,0,0.7, 0.5};
BooleanDifference(21) = { Volume{1}; Delete; }{ Volume{10:15,20}; Delete; };
