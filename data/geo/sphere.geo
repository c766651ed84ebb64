// Sphere r 1: not sweepable (single closed face, no source/target pair, no chain).
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.2;
Sphere(1) = {0, 0, 0, 1};
