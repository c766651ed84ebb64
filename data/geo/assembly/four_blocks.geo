// Four volumes with sweep order dependencies, after White & Tautges 2000, Figure 10 (rebuilt:
// the figure is not in the text). A slab (volume 1) carries two blocks side by side (volumes 2
// and 4); a third block (volume 3) sits on volume 2. The slab's top is split into the two contact
// faces, so the slab is many-to-one with those faces as sources: volumes 2 and 4 must be swept
// down onto it, and volume 3 onto volume 2. A valid meshing order is 3, 4, 2, 1.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.5;
Box(1) = {0, 0, 0, 2, 1, 0.5};
Box(2) = {0, 0, 0.5, 1, 1, 1};
Box(3) = {0, 0, 1.5, 1, 1, 1};
Box(4) = {1, 0, 0.5, 1, 1, 0.7};
BooleanFragments{ Volume{1:4}; Delete; }{}
