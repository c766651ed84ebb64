// Probe shape of the multisweep (doc/multisweep.md, "Shapes the repository did not have"; data/geo/probe/README.md).
// Regenerate: gmsh overlapping_counterbores.geo -2 -format msh41 -save_all -clscale 1 -o overlapping_counterbores.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.25;
Box(1) = {0,0,0, 5,3,1.5};
Cylinder(2) = {2,1.5,-0.1, 0,0,1.7, 0.25};
Cylinder(3) = {3,1.5,-0.1, 0,0,1.7, 0.25};
Cylinder(4) = {2,1.5,1.0, 0,0,0.6, 0.7};
Cylinder(5) = {3,1.5,1.0, 0,0,0.6, 0.7};
BooleanDifference(6) = { Volume{1}; Delete; }{ Volume{2:5}; Delete; };
