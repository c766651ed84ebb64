// A meander (S-shaped) profile: a 7 x 1.84 bar with a notch 1.613 deep cut from the top at
// x = 1.5..2.5 and one cut from the bottom at x = 4.5..5.5, extruded 4 along z: a one-to-one sweep
// with submapped sources and targets of 12 sides. At the default size (diagonal / 20 = 0.413) the
// notches' depth (3.9 sizes) and the bar's height (4.45 sizes) round to the same count (4): the
// lattice polygon would then have each notch's bottom on the opposite side of the bar.
//   gmsh meander.geo -2 -format msh41 -save_all -o meander.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.2;
H = 1.84; D = 1.613;
Point(1) = {0, 0, 0}; Point(2) = {4.5, 0, 0}; Point(3) = {4.5, D, 0}; Point(4) = {5.5, D, 0};
Point(5) = {5.5, 0, 0}; Point(6) = {7, 0, 0}; Point(7) = {7, H, 0}; Point(8) = {2.5, H, 0};
Point(9) = {2.5, H - D, 0}; Point(10) = {1.5, H - D, 0}; Point(11) = {1.5, H, 0}; Point(12) = {0, H, 0};
For k In {1:11}
  Line(k) = {k, k + 1};
EndFor
Line(12) = {12, 1};
Curve Loop(1) = {1:12};
Plane Surface(1) = {1};
Extrude {0, 0, 4} { Surface{1}; }
