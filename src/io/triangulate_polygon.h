// Splits one polygon of a mesh file into triangles: ear clipping in the
// polygon's best-fit plane, falling back to a fan when the polygon is too
// degenerate (or self-intersecting) for ear clipping to finish.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ninety {

// Appends triangles, as index triples, to `triangles`, keeping the polygon's
// winding. `corners` are 0-based indices into x/y/z, all valid, count >= 3.
// Faces with a repeated vertex are meaningful defects that validation and
// repair count, so none is refused here: a triangle is appended as it is;
// a polygon first loses the corners equal to their (cyclic) predecessor,
// then gives (kept - 2) triangles when 3 or more distinct corners remain
// (a vertex the outline visits twice, a b a c, may still give a triangle
// repeating it), else one triangle "a b b". Triangles and quads are the
// fast common cases.
void triangulate_polygon(const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& z, const int32_t* corners, std::size_t count,
                         std::vector<int32_t>& triangles);

}  // namespace ninety
