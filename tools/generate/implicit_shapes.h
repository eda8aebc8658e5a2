// Implicit test shapes for marching cubes: each is a scalar field (negative
// inside), a Lipschitz bound for empty-space skipping and a box that holds the
// surface with some margin. The seed moves, rotates or re-draws the shape so
// different seeds give different grids of triangles; the same seed always
// gives the same mesh (bit for bit with the same libm: the fields use
// std::sin/cos/exp/log).
//
//   sphere       radius 1, centre shifted by up to 0.05 (genus 0)
//   torus        radii 1 and 0.35, randomly rotated (genus 1)
//   blobs        5..8 balls joined by a smooth union, like metaballs (one or
//                more components, possibly with handles)
//   gyroid_ball  the solid { gyroid < 0 } intersected with the unit ball:
//                a closed surface with sharp creases and a high genus
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "generate/marching_cubes.h"
#include "mesh/flat_mesh.h"

namespace ninety::generate {

enum class Shape { Sphere, Torus, Blobs, GyroidBall };

const char* shape_name(Shape kind);                       // "sphere", "torus", "blobs", "gyroid_ball"
std::optional<Shape> shape_from_name(std::string_view name);  // inverse of shape_name

struct ImplicitShape {
  ScalarField field;
  double lipschitz = 0.0;  // |grad field| <= lipschitz everywhere
  std::array<double, 3> lo{{0, 0, 0}}, hi{{0, 0, 0}};  // holds the surface, with margin
};

ImplicitShape make_shape(Shape kind, uint64_t seed);

// Marching cubes of the shape with `resolution` cubic cells along the
// longest side of its box (resolution >= 2). The result is closed.
FlatMesh isosurface(Shape kind, int resolution, uint64_t seed);

// The resolution that gives about `target_triangles` (within ~10% for targets
// above a few thousand), found from a cheap probe extraction: triangle count
// grows like resolution^2.
int resolution_for_triangle_count(Shape kind, std::size_t target_triangles, uint64_t seed);
FlatMesh shape_by_triangle_count(Shape kind, std::size_t target_triangles, uint64_t seed);

}  // namespace ninety::generate
