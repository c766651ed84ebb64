// Planar profile in the xz half-plane (x in [2,4], z in [0,2]) with a circular hole
// (centre (3,0,1), r 0.4), revolved by 120 degrees about the z axis. The profile does not
// touch the axis. Rotational sweep: source = start meridian face (y=0), target = end meridian face.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Rectangle(1) = {2, 0, 0, 2, 2, 0};
Rotate {{1, 0, 0}, {0, 0, 0}, Pi/2} { Surface{1}; }   // now in the plane y=0: x in [2,4], z in [0,2]
Disk(2) = {3, 1, 0, 0.4, 0.4};
Rotate {{1, 0, 0}, {0, 0, 0}, Pi/2} { Surface{2}; }
BooleanDifference(3) = { Surface{1}; Delete; }{ Surface{2}; Delete; };
Extrude {{0, 0, 1}, {0, 0, 0}, 2*Pi/3} { Surface{3}; }
