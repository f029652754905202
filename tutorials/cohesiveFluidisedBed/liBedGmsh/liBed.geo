// cohesiveFoam tutorial cohesiveFluidisedBed/liBedGmsh
//
// The 2D reference bed (../liBed2D) meshed with gmsh: a structured quad mesh
// of the bed's front face, extruded one cell deep and recombined to hexes.
// The Allrun passes the geometry and resolution of ../liBed2D/system/
// meshParameters (gmsh -setnumber name value); the defaults below are the
// same values, for running gmsh by hand.
//
// Patches (physical surfaces) are named as in ../liBed2D/system/blockMeshDict.

If (!Exists(width))  width  = 0.0508; EndIf   // L_bed [m], Table 5
If (!Exists(height)) height = 0.13;   EndIf   // H_bed [m], Table 5
If (!Exists(depth))  depth  = 0.0032; EndIf   // W_bed [m], Table 5
If (!Exists(nx))     nx     = 42;     EndIf   // cells across the width
If (!Exists(ny))     ny     = 108;    EndIf   // cells along the height

Point(1) = {0,     0,      0};
Point(2) = {width, 0,      0};
Point(3) = {width, height, 0};
Point(4) = {0,     height, 0};

Line(1) = {1, 2};   // bottom: distributor
Line(2) = {2, 3};   // right wall
Line(3) = {3, 4};   // top: outlet
Line(4) = {4, 1};   // left wall

Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};

Transfinite Curve{1, 3} = nx + 1;
Transfinite Curve{2, 4} = ny + 1;
Transfinite Surface{1};
Recombine Surface{1};

// ext[0]: the extruded (z = depth) face, ext[1]: the volume,
// ext[2..5]: the faces swept by lines 1..4
ext[] = Extrude {0, 0, depth} { Surface{1}; Layers{1}; Recombine; };

Physical Surface("inlet")        = {ext[2]};
Physical Surface("walls")        = {ext[3], ext[5]};
Physical Surface("outlet")       = {ext[4]};
Physical Surface("frontAndBack") = {1, ext[0]};
Physical Volume("bed")           = {ext[1]};
