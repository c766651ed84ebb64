// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh wedge_hole.geo -2 -format msh41 -save_all -clscale 1 -o wedge_hole.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Point(1)={0,0,0}; Point(2)={5,0,0}; Point(3)={5,0,1.0}; Point(4)={0,0,2.0};
Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,4}; Line(4)={4,1};
Curve Loop(1)={1:4}; Plane Surface(1)={1};
Extrude{0,4,0}{ Surface{1}; }
Cylinder(10) = {2.5,2,-0.1, 0,0,0.8, 0.6};
BooleanDifference(11) = { Volume{1}; Delete; }{ Volume{10}; Delete; };
