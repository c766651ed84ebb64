// A round bar (radius 0.35) bent twice (periodic linking surfaces curving one way, then the other
// and out of the plane): volume 1 revolves the disk 90 degrees about a vertical axis at distance
// 1, volume 2 revolves the end face of volume 1 90 degrees the other way about a parallel axis,
// volume 3 revolves the end face of volume 2 60 degrees about a horizontal axis (a bend out of
// the plane). Coherence makes the end faces shared.
//   gmsh s_bend.geo -2 -format msh41 -save_all -o s_bend.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.08;
Disk(1) = {0, 0, 0, 0.35};
Rotate {{0, 1, 0}, {0, 0, 0}, Pi/2} { Surface{1}; }   // in the plane x = 0, facing +x
a[] = Extrude {{0, 0, 1}, {0, 1, 0}, Pi/2} { Surface{1}; };  // to (1, 1, 0), facing +y
b[] = Extrude {{0, 0, 1}, {2, 1, 0}, -Pi/2} { Surface{a[0]}; };  // to (2, 2, 0), facing +x
c[] = Extrude {{0, 1, 0}, {2, 2, 1.2}, -Pi/3} { Surface{b[0]}; };  // bend up about a y axis
Coherence;
