// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh socket_screw.geo -2 -format msh41 -save_all -clscale 1 -o socket_screw.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.2;
Cylinder(1) = {0,0,0, 0,0,1.5, 1.5};
Point(101)={0.6,0,0.8}; Point(102)={0.3,0.5196,0.8}; Point(103)={-0.3,0.5196,0.8}; Point(104)={-0.6,0,0.8}; Point(105)={-0.3,-0.5196,0.8}; Point(106)={0.3,-0.5196,0.8};
Line(101)={101,102}; Line(102)={102,103}; Line(103)={103,104}; Line(104)={104,105}; Line(105)={105,106}; Line(106)={106,101};
Curve Loop(101)={101:106}; Plane Surface(101)={101};
ex[] = Extrude{0,0,0.8}{ Surface{101}; };
Cylinder(20) = {0,0,-0.1, 0,0,0.6, 0.4};
BooleanDifference(30) = { Volume{1}; Delete; }{ Volume{ex[1],20}; Delete; };
