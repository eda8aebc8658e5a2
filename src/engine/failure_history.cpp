// Per-triangle failure counts (see failure_history.h).
#include "engine/failure_history.h"

namespace ninety {

int32_t FailureHistory::failures(const CornerMesh& mesh, int32_t t) const {
  const auto it = records_.find(t);
  if (it == records_.end() || !mesh.face_alive(t) || it->second.corners != corners_of(mesh, t)) return 0;
  return it->second.count;
}

void FailureHistory::failed(const CornerMesh& mesh, int32_t t) {
  if (!mesh.face_alive(t)) return;
  Record& record = records_[t];
  const std::array<int32_t, 3> now = corners_of(mesh, t);
  if (record.corners != now) record = Record{now, 0};
  ++record.count;
}

void FailureHistory::prune(const CornerMesh& mesh) {
  for (auto it = records_.begin(); it != records_.end();) {
    const int32_t t = it->first;
    if (!mesh.face_alive(t) || it->second.corners != corners_of(mesh, t))
      it = records_.erase(it);
    else
      ++it;
  }
}

}  // namespace ninety
