// Half cylinder (radius 1, along z) whose top is cut by a plane tilted 50 degrees about the x
// axis. The curved linking surface meets the tilted target at about 40 and 140 degrees, so its
// corners by angle are End, End, End, Side (sum 3, not mappable) and detection refuses it;
// verification makes the 140 degree corner an End (Shepherd et al. 2000, Figure 17).
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 4, 1, Pi};
Box(2) = {-2, -0.5, 2, 4, 4, 4};
Rotate{{1, 0, 0}, {0, 0, 2}, 50 * Pi / 180} { Volume{2}; }
BooleanDifference(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};
Mesh.MeshSizeMax = 0.15;
