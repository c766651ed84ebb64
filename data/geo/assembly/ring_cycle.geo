// A cyclic sweep dependency on purpose: a tube cut into four 90-degree sectors. Each sector sweeps
// around the ring from one cut face to the next, so volume 1 needs 2 meshed before it, 2 needs 3,
// 3 needs 4 and 4 needs 1.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.4;
For i In {0:3}
  Cylinder(10 + i) = {0, 0, 0, 0, 0, 1, 2, Pi/2};
  Cylinder(20 + i) = {0, 0, 0, 0, 0, 1, 1, Pi/2};
  BooleanDifference(30 + i) = { Volume{10 + i}; Delete; }{ Volume{20 + i}; Delete; };
  Rotate{{0, 0, 1}, {0, 0, 0}, i * Pi / 2}{ Volume{30 + i}; }
EndFor
BooleanFragments{ Volume{30:33}; Delete; }{}
