// A plate with three holes of different radii, extruded: an all-quad source with holes and
// periodic hole walls (sweep_mesh tests).
//   gmsh plate_three_holes.geo -2 -format msh41 -save_all -o plate_three_holes.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Mesh.MeshSizeFromCurvature = 16;  // small holes get enough facets for the quads
Rectangle(1) = {0, 0, 0, 4, 2.5};
Disk(2) = {1, 1.2, 0, 0.5};
Disk(3) = {2.5, 0.8, 0, 0.25};
Disk(4) = {3.2, 1.8, 0, 0.12};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2, 3, 4}; Delete; }
Extrude {0, 0, 1.2} { Surface{1}; }
