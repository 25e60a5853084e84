// A thin plate, 10 x 10 x 0.5, with a hole of radius 2 in its middle: few tets
// across its thickness, for bench/quality_vs.sh.
// gmsh -3 -format msh41 thin_plate.geo -o thin_plate.msh
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 10, 10, 0.5};
Cylinder(2) = {5, 5, -0.1, 0, 0, 0.7, 2};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Physical Volume("plate", 1) = {3};
Physical Surface("skin", 1) = Boundary{ Volume{3}; };
// The mesh as gmsh's Delaunay makes it, without its optimisers (the swappers' input).
Mesh.Optimize = 0;
Mesh.OptimizeNetgen = 0;
Mesh.MeshSizeMax = 0.2;
Mesh.MeshSizeMin = 0.2;
