// Splits one polygon of a mesh file into triangles: ear clipping in the
// polygon's best-fit plane, falling back to a fan when the polygon is too
// degenerate (or self-intersecting) for ear clipping to finish.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ninety {

// Appends (count - 2) triangles, as index triples, to `triangles`, keeping the
// polygon's winding. `corners` are 0-based indices into x/y/z, all valid and
// distinct, count >= 3. Triangles and quads are the fast common cases.
void triangulate_polygon(const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& z, const int32_t* corners, std::size_t count,
                         std::vector<int32_t>& triangles);

}  // namespace ninety
