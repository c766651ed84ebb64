// Cylinder radius 1, height 3, axis z. Sweep z one_to_one (disk caps -> disk caps).
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Cylinder(1) = {0, 0, 0, 0, 0, 3, 1};
