// RecentAnswers: the last few answers one thread computed to questions about
// the input surface, for the questions an attempt asks again: the improving
// retry of a vertex whose strict relocation failed (the mesh is as it was)
// asks for the same ring seed and the same surface domain, and so does the
// same vertex from the next bad triangle. An answer must be a function of
// its question and the surface, so results are the same with or without it.
// Kept per thread by its user (thread_local), so no locking.
#pragma once
#include <cstdint>

#include "mesh/vec3.h"

namespace ninety {

// Which surface (SurfaceIndex::serial()), about which point, how far, and
// a direction (zero for a question without one).
struct SurfaceQuestion {
  uint64_t surface = 0;
  Vec3 center;
  double radius = 0;
  Vec3 direction;

  bool operator==(const SurfaceQuestion& o) const {
    return surface == o.surface && radius == o.radius && center.x == o.center.x && center.y == o.center.y &&
           center.z == o.center.z && direction.x == o.direction.x && direction.y == o.direction.y &&
           direction.z == o.direction.z;
  }
};

template <class Answer, int N>
class RecentAnswers {
 public:
  // The answer remembered for `q`, or null.
  const Answer* find(const SurfaceQuestion& q) const {
    for (int i = 0; i < filled_; ++i)
      if (questions_[i] == q) return &answers_[i];
    return nullptr;
  }
  // Where to put the answer to `q`, in place of the oldest one.
  Answer& remember(const SurfaceQuestion& q) {
    const int i = next_;
    next_ = (next_ + 1) % N;
    if (filled_ < N) ++filled_;
    questions_[i] = q;
    return answers_[i];
  }

 private:
  SurfaceQuestion questions_[N];
  Answer answers_[N];
  int filled_ = 0, next_ = 0;
};

}  // namespace ninety
