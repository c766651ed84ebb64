// A 2 x 1.2 plate with a round hole (radius 0.3, off the axis), extruded 2 along z while it turns
// by `twist` about the z axis (default 90 degrees). Built-in kernel: gmsh 4.8's OpenCASCADE kernel
// has no twisting extrusion. Source z=0 (S1), target z=2, linking: four ruled sides and four
// quarter-hole walls. Swept hexahedra test (test_sweep_hexahedra): rotated and twisted layers.
//   gmsh twisted_plate.geo -2 -format msh41 -save_all -o twisted_plate.msh
//   gmsh twisted_plate.geo -setnumber twist 3.14159265358979 -2 -format msh41 -save_all -o twisted_plate_180.msh
DefineConstant[ twist = Pi/2 ];
lc = 0.15;
Point(1) = {-1,-0.6,0,lc}; Point(2) = {1,-0.6,0,lc}; Point(3) = {1,0.6,0,lc}; Point(4) = {-1,0.6,0,lc};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};
Point(5) = {0.3,0,0,lc}; Point(6) = {0.6,0,0,lc}; Point(7) = {0.3,0.3,0,lc}; Point(8) = {0,0,0,lc}; Point(9) = {0.3,-0.3,0,lc};
Circle(5) = {6,5,7}; Circle(6) = {7,5,8}; Circle(7) = {8,5,9}; Circle(8) = {9,5,6};
Curve Loop(1) = {1,2,3,4}; Curve Loop(2) = {5,6,7,8};
Plane Surface(1) = {1,2};
Extrude { {0,0,2}, {0,0,1}, {0,0,0}, twist } { Surface{1}; }
