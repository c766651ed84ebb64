// A plate with two round holes, extruded; its triangulation (h = 0.1) is coarser than the hex
// mesh it is swept with (size 0.03), so the hole walls are faceted and the rows of their linking
// meshes wobble off the straight columns (sweep_hexahedra tests).
//   gmsh faceted_holes_plate.geo -2 -format msh41 -save_all -o faceted_holes_plate.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.1;
Rectangle(1) = {0, 0, 0, 2, 1.2, 0.25};
Disk(2) = {0.6, 0.6, 0, 0.25};
Disk(3) = {1.45, 0.6, 0, 0.18};
BooleanDifference(4) = { Surface{1}; Delete; }{ Surface{2, 3}; Delete; };
Extrude {0, 0, 0.6} { Surface{4}; }
