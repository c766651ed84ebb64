// Disc of radius 3 and height 3 with a slot across its top (x in [-2.4, 2.4], y in [-0.4, 0.4], depth
// 1) over two blind holes from the bottom (r 0.6 at (0.9, 0.3) and r 0.5 at (-1.2, -0.2), depth 1.1):
// each circle crosses one long side of the slot twice, one of them 10 degrees from the circle's seam
// vertex (a short sector there). Sweep z, many_to_many; six pieces.
// Regenerate: gmsh keyway_holes.geo -2 -format msh41 -save_all -clscale 1 -o keyway_holes.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Cylinder(1) = {0, 0, 0, 0, 0, 3, 3};
Box(2) = {-2.4, -0.4, 2.0, 4.8, 0.8, 1.1};
Cylinder(3) = {0.9, 0.3, -0.1, 0, 0, 1.2, 0.6};
Cylinder(4) = {-1.2, -0.2, -0.1, 0, 0, 1.2, 0.5};
BooleanDifference(5) = { Volume{1}; Delete; }{ Volume{2, 3, 4}; Delete; };
