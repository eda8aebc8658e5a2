// Machined parts: closed convex polyhedra with sharp creases, as CAD
// exports them before a scanner or a mesher makes them fine and irregular
// (gen subdivides and jitters them within their faces).
//
// bevelled_box: the cube [-1, 1]^3 with its four vertical edges cut by a
// 45-degree bevel of width `bevel` (0 < bevel < 1): the bevels turn by 45
// degrees, the rims of top and bottom by 90. capped_cylinder: a prism of
// `sides` sides, radius 1 and height 2, with flat caps; its rims turn by
// 90 degrees.
// Faces outward and counter-clockwise; polygons split as fans.
#pragma once
#include "mesh/flat_mesh.h"

namespace ninety::generate {

FlatMesh bevelled_box(double bevel);
FlatMesh capped_cylinder(int sides);

}  // namespace ninety::generate
