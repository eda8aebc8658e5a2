// HopelessStarMemo: the vertex stars a relocation has already proven
// hopeless (no point under them in every ring edge's slab), remembered per
// thread by their geometry.
//
// A pass tries each vertex of every bad triangle, and neighbouring bad
// triangles share vertices: on a 1M-triangle scan's first round, 165,000
// stars were proven hopeless, only 33,000 of them different. The verdict
// depends only on the star's positions (v and its ring, in order), the
// fold bound it was proven for (escalated attempts allow more fold) and the
// input surface, which never changes, so an entry stays true for the whole
// run. Stars are told apart by a 128-bit fingerprint of those positions'
// and that bound's bits; a hit gives the verdict a recomputation would, so
// the result does not depend on which thread saw a star first.
#pragma once
#include <cstdint>
#include <vector>

#include "mesh/vec3.h"

namespace ninety {

class HopelessStarMemo {
 public:
  // `star` is v followed by its ring, in ring order; fold_cos the cosine of
  // the fold bound the verdict was (is) proven for (AngleBounds::cos_fold).
  static bool known(int32_t v, const std::vector<Vec3>& star, double fold_cos);
  static void remember(int32_t v, const std::vector<Vec3>& star, double fold_cos);
};

}  // namespace ninety
