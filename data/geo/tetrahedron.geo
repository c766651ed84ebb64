// Tetrahedron (0,0,0),(2,0,0),(0,2,0),(0,0,2): not sweepable (4 triangular faces, no mappable face).
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Point(1) = {0, 0, 0}; Point(2) = {2, 0, 0}; Point(3) = {0, 2, 0}; Point(4) = {0, 0, 2};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 1};
Line(4) = {1, 4}; Line(5) = {2, 4}; Line(6) = {3, 4};
Curve Loop(1) = {1, 2, 3};   Plane Surface(1) = {1};  // z = 0
Curve Loop(2) = {1, 5, -4};  Plane Surface(2) = {2};  // y = 0
Curve Loop(3) = {2, 6, -5};  Plane Surface(3) = {3};  // x + y + z = 2
Curve Loop(4) = {3, 4, -6};  Plane Surface(4) = {4};  // x = 0
Surface Loop(1) = {1, 2, 3, 4};
Volume(1) = {1};
