// A cube [0,2]^3 whose four top edges are chamfered at 45 degrees (width 0.4). Sweepable along
// z with the top face and the four bevels as one composite source (faceted at 135 degrees to
// the top, 120 degrees to each other at the corners) and the bottom as target.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.25;
Box(1) = {0, 0, 0, 2, 2, 2};
// the top edges of the box: the curves of the top face z=2
top() = Surface In BoundingBox{-0.1, -0.1, 1.9, 2.1, 2.1, 2.1};
e() = Boundary{Surface{top()};};
s() = {};
For i In {0 : #e()-1}
  s() += top();
EndFor
Chamfer{1}{Abs(e())}{s()}{0.4}
