// Box 4 x 3 x 2 with a cylindrical through hole (r 0.6) along z. Sweep z one_to_one.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.25;
Box(1) = {0, 0, 0, 4, 3, 2};
Cylinder(2) = {2, 1.5, -0.5, 0, 0, 3, 0.6};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
