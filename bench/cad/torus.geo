// A solid torus (major radius 1, minor radius 0.3), meshed for bench/quality_vs.sh.
// gmsh -3 -format msh41 torus.geo -o torus.msh
SetFactory("OpenCASCADE");
Torus(1) = {0, 0, 0, 1, 0.3};
Physical Volume("torus", 1) = {1};
Physical Surface("skin", 1) = Boundary{ Volume{1}; };
// The mesh as gmsh's Delaunay makes it, without its optimisers (the swappers' input).
Mesh.Optimize = 0;
Mesh.OptimizeNetgen = 0;
Mesh.MeshSizeMax = 0.045;
Mesh.MeshSizeMin = 0.045;
