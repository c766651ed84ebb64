// Cone: base disk r 1 at z=0, apex at (0,0,2): not sweepable (the apex degenerates; no target).
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.2;
Cone(1) = {0, 0, 0, 0, 0, 2, 1, 0};
