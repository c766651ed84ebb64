// Box 4 x 3 x 2 with a cylindrical blind hole (r 0.6, depth 1.2) from the top face (z=2).
// Sweep z, many_to_one: sources = top face (annulus) + hole bottom (disk at z=0.8); target = bottom face.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.4;
Box(1) = {0, 0, 0, 4, 3, 2};
Cylinder(2) = {2, 1.5, 0.8, 0, 0, 1.2, 0.6};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
