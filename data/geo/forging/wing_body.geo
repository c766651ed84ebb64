// An aircraft-like body: a fuselage (cylinder along x, radius 0.8, length 12, with a cone nose)
// carrying swept main wings, a swept tailplane and a vertical fin (thin boxes), a canopy (a sphere
// bulging from the top of the fuselage) and two spherical nacelles under the wings, fused into ONE
// volume. Not sweepable: the canopy and the nacelles are closed round faces that no layer of
// hexahedra along any direction can follow (each would have to be split into a source and a
// target half), and forging types cannot change that.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.4;
Cylinder(1) = {0, 0, 0, 12, 0, 0, 0.8};
Cone(2) = {-3, 0, 0, 3, 0, 0, 0.05, 0.8};
Box(3) = {4, -6, -0.12, 2.2, 12, 0.24};
Rotate{{0, 0, 1}, {5, 0, 0}, -0.3} { Volume{3}; }
Box(4) = {10, -2.5, -0.08, 1.2, 5, 0.16};
Rotate{{0, 0, 1}, {10.6, 0, 0}, -0.3} { Volume{4}; }
Box(5) = {10, -0.08, 0.3, 1.4, 0.16, 2.2};
Sphere(6) = {1.5, 0, 0.55, 0.6};
Sphere(7) = {5.5, 2.6, -0.35, 0.4};
Sphere(8) = {5.5, -2.6, -0.35, 0.4};
BooleanUnion(9) = { Volume{1}; Delete; }{ Volume{2, 3, 4, 5, 6, 7, 8}; Delete; };
