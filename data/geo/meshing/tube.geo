// A tube: annular caps (two circles, periodic scheme) swept along z.
//   gmsh tube.geo -2 -format msh41 -save_all -o tube.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.2;
Cylinder(1) = {0, 0, 0, 0, 0, 2, 1.0};
Cylinder(2) = {0, 0, 0, 0, 0, 2, 0.5};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
