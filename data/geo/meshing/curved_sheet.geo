// A solid cylinder sector of 270 degrees (radius 1, height 1.2): its curved side is one face, a
// sheet bent round three quarters of a turn, which projects onto no plane one-to-one (the all-quad
// mesher needs its disk chart). Regenerate:
//   gmsh curved_sheet.geo -2 -format msh41 -save_all -o curved_sheet.msh
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 1.2, 1, 3 * Pi / 2};
Mesh.MeshSizeMax = 0.15;
