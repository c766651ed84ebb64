// A solid cylinder (axis z, radius 5, height 10) with two rectangular notches cut into its side
// on overlapping levels: [-1.5,1.5]x[3.5,6.5]x[3,7] (a window off the wall's seam, y > 0) and
// [3,6]x[-2,2]x[5.5,8.5] (a window on the seam, x > 0). The cylinder wall is a periodic linking
// surface with two holes (Shepherd et al. 2000, §2.2.1) on rows that the interval assignment ties
// to the layers of the caps at z 3, 5.5, 7 and 8.5.
// Sweep z, many_to_many: the bottom and the notches' ceilings face down, the top and the notches'
// floors face up.
// Regenerate: gmsh cylinder_two_windows.geo -2 -format msh41 -save_all -clscale 1 -o cylinder_two_windows.msh
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 10, 5};
Box(2) = {3.5, -1.5, 3, 3, 3, 4};
Rotate {{0, 0, 1}, {0, 0, 0}, Pi/2} { Volume{2}; }
Box(3) = {3.0, -2, 5.5, 3, 4, 3};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Volume{3}; Delete; }
