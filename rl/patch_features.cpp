// Per-patch features (see patch_features.h).
#include "rl/patch_features.h"

#include <algorithm>
#include <cmath>

#include "quality/angles.h"

namespace ninety::rl {

namespace {
bool removes(int k) { return k == 1 || k == 3; }  // ejection, attractor ejection
bool adds(int k) { return k == 2 || k == 4; }     // injection, repeller injection
double scaled_count(int n) { return std::min(n, 3) / 3.0; }
}  // namespace

std::vector<std::string> PatchFeatures::names() {
  std::vector<std::string> n = {"largest_angle",   "middle_angle",    "smallest_angle",  "edge_ratio",
                                "valence_obtuse",  "valence_other_lo", "valence_other_hi", "boundary_vertices",
                                "boundary_edge",   "bad_neighbours",  "effort",          "pass",
                                "vertex_balance",  "obtuse_fraction"};
  for (const char* what : {"face_failed_", "vertex_failed_"})
    for (int k = 0; k < kOperatorCount; ++k) n.push_back(what + std::string(operator_name(static_cast<Operator>(k))));
  return n;
}

void PatchFeatures::reset() {
  vertices_.clear();
  faces_.clear();
  candidates_.clear();
}

void PatchFeatures::begin_pass(const ScheduleState& state, int64_t input_vertices, double vertex_budget) {
  state_ = state;
  input_vertices_ = std::max<int64_t>(1, input_vertices);
  vertex_budget_ = vertex_budget;
}

const PatchFeatures::VertexHistory* PatchFeatures::vertex_history(const CornerMesh& mesh, int32_t v) const {
  const auto it = vertices_.find(v);
  if (it == vertices_.end()) return nullptr;
  const VertexHistory& h = it->second;
  if (h.epoch == 0 || h.x != mesh.x[v] || h.y != mesh.y[v] || h.z != mesh.z[v]) return nullptr;
  return &h;
}

bool PatchFeatures::face_history_valid(const CornerMesh& mesh, int32_t t) const {
  const auto it = faces_.find(t);
  if (it == faces_.end()) return false;
  const FaceHistory& f = it->second;
  for (int k = 0; k < 3; ++k) {
    const int32_t v = mesh.V[3 * t + k];
    const VertexHistory* h = vertex_history(mesh, v);
    if (f.v[k] != v || !h || h->epoch != f.epoch[k]) return false;
  }
  return true;
}

Vector PatchFeatures::allowed(const CornerMesh& mesh) const {
  // The engine's vertex budget (Remesher::run_pass_here): no ejection at
  // (1 - budget) x input vertices, no injection at (1 + budget) x.
  const double v = mesh.live_vertices(), v_in = static_cast<double>(input_vertices_);
  const bool can_remove = std::floor(v - (1.0 - vertex_budget_) * v_in) > 0;
  const bool can_add = std::floor((1.0 + vertex_budget_) * v_in - v) > 0;
  Vector a = Vector::Ones(kOperatorCount);
  for (int k = 0; k < kOperatorCount; ++k)
    if ((removes(k) && !can_remove) || (adds(k) && !can_add)) a[k] = 0.0;
  return a;
}

Matrix PatchFeatures::compute(const CornerMesh& mesh, const std::vector<int32_t>& candidates) {
  Matrix f = Matrix::Zero(kSize, static_cast<Eigen::Index>(candidates.size()));
  candidates_.resize(candidates.size());
  const double cos_bad = cos_degrees(90.0);
  // Context shared by every candidate of the pass.
  const double effort = std::min(state_.effort, 5) / 5.0;
  const double pass = std::min(state_.operator_pass, 100) / 100.0;
  const double balance = static_cast<double>(mesh.live_vertices()) / static_cast<double>(input_vertices_) - 1.0;
  const double vertex_balance = std::clamp(0.5 + balance / (2.0 * vertex_budget_), 0.0, 1.0);
  const double obtuse_fraction =
      static_cast<double>(state_.obtuse) / static_cast<double>(std::max<int64_t>(1, state_.obtuse_initial));

  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const int32_t t = candidates[i];
    const auto col = static_cast<Eigen::Index>(i);
    std::array<int32_t, 3> v{mesh.V[3 * t], mesh.V[3 * t + 1], mesh.V[3 * t + 2]};
    candidates_[i] = {t, v[0], v[1], v[2]};
    const Vec3 p[3] = {position(mesh, v[0]), position(mesh, v[1]), position(mesh, v[2])};
    double ang[3];
    triangle_angles(p[0], p[1], p[2], ang);
    int worst = 0;
    for (int k = 1; k < 3; ++k)
      if (ang[k] > ang[worst]) worst = k;
    double sorted[3] = {ang[0], ang[1], ang[2]};
    std::sort(sorted, sorted + 3);
    f(0, col) = (sorted[2] - 90.0) / 90.0;
    f(1, col) = sorted[1] / 90.0;
    f(2, col) = sorted[0] / 60.0;
    double shortest = 1e300, longest = 0;
    for (int k = 0; k < 3; ++k) {
      const double len = std::sqrt(norm2(p[(k + 1) % 3] - p[k]));
      shortest = std::min(shortest, len);
      longest = std::max(longest, len);
    }
    f(3, col) = longest > 0 ? shortest / longest : 0.0;
    const double val_obtuse = mesh.valence(v[static_cast<std::size_t>(worst)]);
    const double val_a = mesh.valence(v[static_cast<std::size_t>((worst + 1) % 3)]);
    const double val_b = mesh.valence(v[static_cast<std::size_t>((worst + 2) % 3)]);
    f(4, col) = std::min(val_obtuse, 18.0) / 12.0;
    f(5, col) = std::min(std::min(val_a, val_b), 18.0) / 12.0;
    f(6, col) = std::min(std::max(val_a, val_b), 18.0) / 12.0;
    int boundary_vertices = 0, boundary_edges = 0, bad_neighbours = 0;
    for (int k = 0; k < 3; ++k) {
      boundary_vertices += mesh.is_boundary_vertex(v[static_cast<std::size_t>(k)]);
      const int32_t o = mesh.O[3 * t + k];
      if (o < 0) {
        ++boundary_edges;
        continue;
      }
      const int32_t n = CornerMesh::face_of(o);
      const Vec3 a = position(mesh, mesh.V[3 * n]), b = position(mesh, mesh.V[3 * n + 1]),
                 c = position(mesh, mesh.V[3 * n + 2]);
      bad_neighbours += is_bad_triangle(a, b, c, cos_bad);
    }
    f(7, col) = boundary_vertices / 3.0;
    f(8, col) = boundary_edges > 0 ? 1.0 : 0.0;
    f(9, col) = bad_neighbours / 3.0;
    f(10, col) = effort;
    f(11, col) = pass;
    f(12, col) = vertex_balance;
    f(13, col) = obtuse_fraction;
    const FaceHistory* face = face_history_valid(mesh, t) ? &faces_.at(t) : nullptr;
    for (int k = 0; k < kOperatorCount; ++k) {
      const auto uk = static_cast<std::size_t>(k);
      int at_face = face ? face->failed[uk] : 0, at_vertex = 0;
      for (int32_t u : v)
        if (const VertexHistory* h = vertex_history(mesh, u)) at_vertex = std::max<int>(at_vertex, h->failed[uk]);
      f(14 + k, col) = scaled_count(at_face);
      f(14 + kOperatorCount + k, col) = scaled_count(at_vertex);
    }
  }
  return f;
}

void PatchFeatures::record(const CornerMesh& mesh, std::size_t index, Operator op, bool ok) {
  // A success changes the patch (its vertices move or go), which clears its
  // histories by itself; only failures are written down.
  if (ok || index >= candidates_.size()) return;
  const auto& c = candidates_[index];
  const int32_t t = c[0];
  const auto k = static_cast<std::size_t>(op);
  // The face's record is kept when it still is the same triangle where it was.
  const bool face_was_valid = mesh.face_alive(t) && face_history_valid(mesh, t);
  for (int j = 1; j <= 3; ++j) {
    const int32_t u = c[static_cast<std::size_t>(j)];
    if (u < 0 || !mesh.vertex_alive(u)) continue;
    VertexHistory& h = vertices_[u];
    if (!vertex_history(mesh, u)) {  // moved (a shake) or never seen: start afresh here
      const uint32_t epoch = h.epoch + 1;
      h = VertexHistory{};
      h.x = mesh.x[u], h.y = mesh.y[u], h.z = mesh.z[u];
      h.epoch = epoch;
    }
    h.failed[k] = static_cast<uint8_t>(std::min(255, h.failed[k] + 1));
  }
  if (!mesh.face_alive(t)) return;
  FaceHistory& f = faces_[t];
  if (!face_was_valid) {
    f = FaceHistory{};
    for (int j = 0; j < 3; ++j) {
      f.v[static_cast<std::size_t>(j)] = mesh.V[3 * t + j];
      const VertexHistory* h = vertex_history(mesh, mesh.V[3 * t + j]);
      f.epoch[static_cast<std::size_t>(j)] = h ? h->epoch : 0;
    }
  }
  f.failed[k] = static_cast<uint8_t>(std::min(255, f.failed[k] + 1));
}

}  // namespace ninety::rl
