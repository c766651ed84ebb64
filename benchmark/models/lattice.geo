// An N x N x N lattice of blocks, each with a vertical through hole, conformal (neighbours share
// their faces): an N x N grid of unit squares with a hole is extruded N times, each layer from the
// top faces of the previous one, then `Coherence` merges the coincident side faces.
//   gmsh lattice.geo -2 -format msh41 -save_all -setnumber N 10 -o lattice_10.msh   (1000 volumes)
SetFactory("OpenCASCADE");
DefineConstant[ N = 4 ];
Mesh.MeshSizeMax = 0.25;
For i In {0:N-1}
  For j In {0:N-1}
    r = news;
    Rectangle(r) = {i, j, 0, 1, 1};
    d = news;
    Disk(d) = {i + 0.5, j + 0.5, 0, 0.25};
    BooleanDifference{ Surface{r}; Delete; }{ Surface{d}; Delete; }
  EndFor
EndFor
For k In {0:N-1}
  layer[] = Surface In BoundingBox{-0.1, -0.1, k - 0.01, N + 0.1, N + 0.1, k + 0.01};
  Extrude {0, 0, 1} { Surface{layer[]}; }
EndFor
Coherence;
