// The pieces of the input surface a new vertex may be sampled on: input
// triangles overlapping the void's ball and facing the same way as the void.
#pragma once
#include <vector>

#include "kernels/dart_sampler.h"
#include "surface/surface_index.h"

namespace ninety {

// A repeated call (the same surface, centre, radius and normal) is answered
// from the last few domains of the calling thread: the same pieces.
void surface_domain(const SurfaceIndex& surface, Vec3 center, double radius, Vec3 mean_normal, SampleDomain& out);

// The parts of the triangles of `domain` inside the axis-aligned cube of
// half-size `half` about `center`, as triangles (each clipped polygon fanned
// from its first corner; pieces of no area dropped): the same surface, only
// nearer the centre.
void clip_to_cube(const SampleDomain& domain, Vec3 center, double half, SampleDomain& out);

}  // namespace ninety
