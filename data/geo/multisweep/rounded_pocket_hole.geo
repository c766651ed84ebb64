// Box 6 x 4 x 3 with a pocket from the top whose corners are rounded ([1.8,3.4] x [1.3,2.7], corner
// radius 0.4, depth 1) and a blind hole from the bottom (centre (3.7, 2), r 0.8, depth 1): seen along
// z the circle crosses the two rounded corners on the right (their walls are mapped quarter
// cylinders). Sweep z, many_to_many; four pieces.
// Regenerate: gmsh rounded_pocket_hole.geo -2 -format msh41 -save_all -clscale 1 -o rounded_pocket_hole.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Rectangle(10) = {1.8, 1.3, 2, 1.6, 1.4, 0.4};
out[] = Extrude {0, 0, 1.1} { Surface{10}; };
Cylinder(3) = {3.7, 2, -0.1, 0, 0, 1.1, 0.8};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{out[1], 3}; Delete; };
