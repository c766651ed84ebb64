// Box 6 x 4 x 3; blind hole from the top (centre (1.5,2), r 0.6, floor at z=2) and a blind hole
// from the bottom (centre (4.5,2), r 0.6, ceiling at z=1.8). The holes do not meet.
// Sweep z, many_to_many: {top face, top-hole floor} -> {bottom face, bottom-hole ceiling}.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Cylinder(2) = {1.5, 2, 2, 0, 0, 1, 0.6};
Cylinder(3) = {4.5, 2, 0, 0, 0, 1.8, 0.6};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
