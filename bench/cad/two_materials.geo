// Two materials: a sphere (radius 0.6) inside a 2 x 2 x 2 box, sharing the sphere's
// surface, each its own Physical Volume, for bench/quality_vs.sh.
// gmsh -3 -format msh41 two_materials.geo -o two_materials.msh
SetFactory("OpenCASCADE");
Box(1) = {-1, -1, -1, 2, 2, 2};
Sphere(2) = {0, 0, 0, 0.6};
BooleanFragments{ Volume{1}; Delete; }{ Volume{2}; Delete; }
inner() = Volume In BoundingBox{-0.7, -0.7, -0.7, 0.7, 0.7, 0.7};
all() = Volume{:};
outer() = all();
outer() -= inner();
sphere() = Surface In BoundingBox{-0.7, -0.7, -0.7, 0.7, 0.7, 0.7};
skin() = Boundary{ Volume{outer()}; };
skin() -= sphere();
Physical Volume("matrix", 1) = {outer()};
Physical Volume("inclusion", 2) = {inner()};
Physical Surface("skin", 1) = {skin()};
Physical Surface("interface", 2) = {sphere()};
// The mesh as gmsh's Delaunay makes it, without its optimisers (the swappers' input).
Mesh.Optimize = 0;
Mesh.OptimizeNetgen = 0;
Mesh.MeshSizeMax = 0.07;
Mesh.MeshSizeMin = 0.07;
