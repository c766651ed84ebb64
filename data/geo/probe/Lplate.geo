// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh Lplate.geo -2 -format msh41 -save_all -clscale 1 -o Lplate.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Point(1)={0,0,0}; Point(2)={6,0,0}; Point(3)={6,2,0}; Point(4)={2,2,0}; Point(5)={2,5,0}; Point(6)={0,5,0};
Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,4}; Line(4)={4,5}; Line(5)={5,6}; Line(6)={6,1};
Curve Loop(1)={1:6}; Plane Surface(1)={1};
Extrude{0,0,1}{ Surface{1}; }
Cylinder(10) = {1,4,1, 0,0,1, 0.6};
BooleanUnion(11) = { Volume{1}; Delete; }{ Volume{10}; Delete; };
Cylinder(12) = {4.5,1,-0.1, 0,0,1.2, 0.4};
Cylinder(13) = {1,4,0.5, 0,0,1.6, 0.3};
BooleanDifference(14) = { Volume{11}; Delete; }{ Volume{12,13}; Delete; };
