// Box 1 x 2 x 3 (non-cubic). Sweepable one_to_one in x, y or z; all faces 4-sided -> submap.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 1, 2, 3};
