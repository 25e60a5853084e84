// A 4 x 2 x 1 box with five cylindrical through holes of different radii, for
// bench/quality_vs.sh.  gmsh -3 -format msh41 box_holes.geo -o box_holes.msh
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 2, 1};
Cylinder(2) = {0.7, 0.6, -0.1, 0, 0, 1.2, 0.3};
Cylinder(3) = {0.7, 1.4, -0.1, 0, 0, 1.2, 0.2};
Cylinder(4) = {2.0, 1.0, -0.1, 0, 0, 1.2, 0.5};
Cylinder(5) = {3.3, 0.6, -0.1, 0, 0, 1.2, 0.15};
Cylinder(6) = {3.3, 1.4, -0.1, 0, 0, 1.2, 0.35};
BooleanDifference(10) = { Volume{1}; Delete; }{ Volume{2:6}; Delete; };
Physical Volume("block", 1) = {10};
Physical Surface("skin", 1) = Boundary{ Volume{10}; };
// The mesh as gmsh's Delaunay makes it, without its optimisers (the swappers' input).
Mesh.Optimize = 0;
Mesh.OptimizeNetgen = 0;
Mesh.MeshSizeMax = 0.07;
Mesh.MeshSizeMin = 0.07;
