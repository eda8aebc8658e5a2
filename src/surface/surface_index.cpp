// Embree-backed ball and closest-point queries on the input surface.
#include "surface/surface_index.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>

#include "mesh/edge_buckets.h"

namespace ninety {

struct SurfaceIndex::Embree {
  RTCDevice device = nullptr;
  RTCScene triangles = nullptr;
  RTCScene segments = nullptr;  // user geometry over the boundary segments
  std::vector<float> segment_bounds;  // 6 per segment
  ~Embree() {
    if (triangles) rtcReleaseScene(triangles);
    if (segments) rtcReleaseScene(segments);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {

// Embree builds the boundary BVH on TBB's threads and calls segment_bounds
// there: it reads the boxes index_boundary wrote on the calling thread and
// writes Embree's own. Both libraries are Debian binaries, not instrumented,
// so ThreadSanitizer cannot see that rtcCommitScene hands the boxes over and
// waits for the build, and reports races (one seen in CI, where a worker took
// a block of the build). Under TSan these state the two hand-offs, as
// scripts/tsan/tbb/ does for the project's own loops; elsewhere they are
// nothing.
#if defined(__SANITIZE_THREAD__)
extern "C" void __tsan_acquire(void* addr);
extern "C" void __tsan_release(void* addr);
void tsan_release(const void* token) { __tsan_release(const_cast<void*>(token)); }
void tsan_acquire(const void* token) { __tsan_acquire(const_cast<void*>(token)); }
#else
void tsan_release(const void*) {}
void tsan_acquire(const void*) {}
#endif

// The two tokens: the caller's boxes to the callbacks before the build, the
// callbacks' boxes back to the caller after it.
const void* boxes_handed_over(const float* boxes) { return boxes; }
const void* build_finished(const float* boxes) { return boxes + 1; }

struct CollectQuery {
  std::vector<int32_t>* out;
};

bool collect_primitive(RTCPointQueryFunctionArguments* args) {
  static_cast<CollectQuery*>(args->userPtr)->out->push_back(static_cast<int32_t>(args->primID));
  return false;
}

struct ClosestQuery {
  const SurfaceIndex* index;
  Vec3 p;
  SurfaceIndex::Closest best;
  double best_d2;
};

bool closest_primitive(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<ClosestQuery*>(args->userPtr);
  const auto t = static_cast<int32_t>(args->primID);
  Vec3 c = closest_point_on_triangle(q->p, q->index->corner(t, 0), q->index->corner(t, 1),
                                     q->index->corner(t, 2));
  double d2 = norm2(c - q->p);
  if (d2 < q->best_d2 || (d2 == q->best_d2 && t < q->best.triangle)) {
    q->best_d2 = d2;
    q->best.point = c;
    q->best.triangle = t;
    // Shrink the search ball (float radius, padded so that ties are still seen).
    float r = static_cast<float>(std::sqrt(d2)) * 1.0001f + 1e-30f;
    if (r < args->query->radius) {
      args->query->radius = r;
      return true;
    }
  }
  return false;
}

void segment_bounds(const RTCBoundsFunctionArguments* args) {
  const auto* boxes = static_cast<const float*>(args->geometryUserPtr);
  tsan_acquire(boxes_handed_over(boxes));
  const float* b = boxes + 6 * args->primID;
  args->bounds_o->lower_x = b[0];
  args->bounds_o->lower_y = b[1];
  args->bounds_o->lower_z = b[2];
  args->bounds_o->upper_x = b[3];
  args->bounds_o->upper_y = b[4];
  args->bounds_o->upper_z = b[5];
  tsan_release(build_finished(boxes));
}

void throw_on_error(RTCDevice device, const char* what) {
  const RTCError error = rtcGetDeviceError(device);
  // Running out of memory is the input's size, not a bug: report it as such.
  if (error == RTC_ERROR_OUT_OF_MEMORY) throw std::bad_alloc();
  if (error != RTC_ERROR_NONE) throw std::runtime_error(std::string("Embree failed: ") + what);
}

RTCPointQuery make_query(Vec3 c, float radius) {
  RTCPointQuery q;
  q.x = static_cast<float>(c.x);
  q.y = static_cast<float>(c.y);
  q.z = static_cast<float>(c.z);
  q.time = 0;
  q.radius = radius;
  return q;
}

}  // namespace

SurfaceIndex::SurfaceIndex(const FlatMesh& input) : SurfaceIndex(input, BoundaryLater{}) {
  index_boundary(input.faces, bucket_edges(input.faces, input.num_vertices()));
}

SurfaceIndex::SurfaceIndex(const FlatMesh& input, BoundaryLater) : embree_(new Embree) {
  static std::atomic<uint64_t> serials{0};
  serial_ = ++serials;
  const std::size_t nv = input.num_vertices(), nf = input.num_faces();
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  xyz_.resize(3 * nv);
  for (std::size_t i = 0; i < nv; ++i) {
    const double p[3] = {input.x[i], input.y[i], input.z[i]};
    for (int k = 0; k < 3; ++k) {
      xyz_[3 * i + k] = p[k];
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  bbox_diagonal_ = nv ? std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                  (hi[2] - lo[2]) * (hi[2] - lo[2]))
                      : 0.0;

  triangles_.resize(nf);
  for (std::size_t t = 0; t < nf; ++t) {
    Triangle& tri = triangles_[t];
    for (int k = 0; k < 3; ++k) tri.corner[k] = input.faces[3 * t + k];
    const auto ti = static_cast<int32_t>(t);
    const Vec3 n = normalized(cross(corner(ti, 1) - corner(ti, 0), corner(ti, 2) - corner(ti, 0)));
    tri.normal[0] = static_cast<float>(n.x);
    tri.normal[1] = static_cast<float>(n.y);
    tri.normal[2] = static_cast<float>(n.z);
  }

  embree_->device = rtcNewDevice(nullptr);
  // Null when Embree could not start; out of memory is said as such (the
  // error of a failed creation is the null device's).
  if (!embree_->device) {
    throw_on_error(nullptr, "creating a device");
    throw std::runtime_error("Embree: cannot create a device");
  }
  RTCDevice dev = embree_->device;

  embree_->triangles = rtcNewScene(dev);
  // Low quality (a Morton build) for the scene and for the geometry: a
  // one-geometry scene is built by Embree's two-level builder, which builds
  // each geometry at the geometry's quality (medium, a SAH build, unless set),
  // not the scene's. Queries are filtered exactly afterwards, so only their
  // speed could differ: the build takes under half the time, the passes
  // the same (see docs/benchmarks.md, "Why the code is as it is", BVH).
  rtcSetSceneBuildQuality(embree_->triangles, RTC_BUILD_QUALITY_LOW);
  RTCGeometry geom = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetGeometryBuildQuality(geom, RTC_BUILD_QUALITY_LOW);
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                         3 * sizeof(float), nv));
  // Null when Embree could not allocate it (its error says why).
  if (!vb) {
    rtcReleaseGeometry(geom);
    throw_on_error(dev, "allocating the vertex buffer");
    throw std::runtime_error("Embree failed: allocating the vertex buffer");
  }
  for (std::size_t i = 0; i < 3 * nv; ++i) vb[i] = static_cast<float>(xyz_[i]);
  // The triangle records are the index buffer (corners first, by stride).
  rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, triangles_.data(), 0,
                             sizeof(Triangle), nf);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(embree_->triangles, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(embree_->triangles);
  throw_on_error(dev, "building the triangle BVH");
}

void SurfaceIndex::index_boundary(const std::vector<int32_t>& faces, const EdgeBuckets& buckets) {
  RTCDevice dev = embree_->device;
  const std::size_t nv = buckets.first.size() - 1;
  // Boundary edges: edges used once, in the order of their (smaller, larger)
  // ends, oriented as in their face.
  for (std::size_t v = 0; v < nv; ++v) {
    const uint64_t* first = buckets.edges.data() + buckets.first[v];
    const uint64_t* last = buckets.edges.data() + buckets.first[v + 1];
    for (const uint64_t* i = first; i < last;) {
      const uint64_t* j = i + 1;
      while (j < last && EdgeBuckets::other_end(*j) == EdgeBuckets::other_end(*i)) ++j;
      if (j == i + 1) {
        const int32_t c = EdgeBuckets::corner(*i);
        boundary_segments_.push_back(EdgeBuckets::from(faces, c));
        boundary_segments_.push_back(EdgeBuckets::to(faces, c));
      }
      i = j;
    }
  }
  const std::size_t ns = boundary_segments_.size() / 2;
  if (ns > 0) {
    const float pad = static_cast<float>(1e-6 * bbox_diagonal_);
    embree_->segment_bounds.resize(6 * ns);
    for (std::size_t s = 0; s < ns; ++s) {
      Vec3 a = vertex(boundary_segments_[2 * s]), b = vertex(boundary_segments_[2 * s + 1]);
      float* o = &embree_->segment_bounds[6 * s];
      o[0] = static_cast<float>(std::min(a.x, b.x)) - pad;
      o[1] = static_cast<float>(std::min(a.y, b.y)) - pad;
      o[2] = static_cast<float>(std::min(a.z, b.z)) - pad;
      o[3] = static_cast<float>(std::max(a.x, b.x)) + pad;
      o[4] = static_cast<float>(std::max(a.y, b.y)) + pad;
      o[5] = static_cast<float>(std::max(a.z, b.z)) + pad;
    }
    embree_->segments = rtcNewScene(dev);
    RTCGeometry user = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(user, static_cast<unsigned>(ns));
    rtcSetGeometryUserData(user, embree_->segment_bounds.data());
    rtcSetGeometryBoundsFunction(user, segment_bounds, nullptr);
    rtcCommitGeometry(user);
    rtcAttachGeometry(embree_->segments, user);
    rtcReleaseGeometry(user);
    tsan_release(boxes_handed_over(embree_->segment_bounds.data()));
    rtcCommitScene(embree_->segments);
    tsan_acquire(build_finished(embree_->segment_bounds.data()));
    throw_on_error(dev, "building the boundary BVH");
  }
}

SurfaceIndex::~SurfaceIndex() = default;

void SurfaceIndex::triangles_near(Vec3 center, double radius, std::vector<int32_t>& out) const {
  RTCPointQuery q = make_query(center, static_cast<float>(radius + 1e-6 * bbox_diagonal_));
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  CollectQuery cq{&out};
  rtcPointQuery(embree_->triangles, &q, &ctx, collect_primitive, &cq);
}

void SurfaceIndex::segments_near(Vec3 center, double radius, std::vector<int32_t>& out) const {
  if (!embree_->segments) return;
  RTCPointQuery q = make_query(center, static_cast<float>(radius + 1e-6 * bbox_diagonal_));
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  CollectQuery cq{&out};
  rtcPointQuery(embree_->segments, &q, &ctx, collect_primitive, &cq);
}

SurfaceIndex::Closest SurfaceIndex::closest_point(Vec3 p) const {
  return closest_point(p, std::numeric_limits<double>::infinity());
}

SurfaceIndex::Closest SurfaceIndex::closest_point(Vec3 p, double within) const {
  ClosestQuery cq{this, p, {}, std::numeric_limits<double>::infinity()};
  // Padded like a ball query, and relatively, so that rounding to float (and
  // a mesh vertex a rounding error off the surface) cannot leave the closest
  // triangle outside.
  const float radius = std::isfinite(within)
                           ? static_cast<float>(within * 1.001 + 1e-6 * bbox_diagonal_)
                           : std::numeric_limits<float>::infinity();
  RTCPointQuery q = make_query(p, radius);
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  rtcPointQuery(embree_->triangles, &q, &ctx, closest_primitive, &cq);
  cq.best.distance = std::sqrt(cq.best_d2);
  return cq.best;
}

std::optional<Vec3> SurfaceIndex::normal_near(Vec3 p) const {
  const Closest near = closest_point(p);
  if (near.triangle < 0) return std::nullopt;
  return triangle_normal(near.triangle);
}

double SurfaceIndex::distance_to_boundary(Vec3 p) const {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t ns = boundary_segments_.size() / 2;
  if (ns == 0) return best;
  // Grow the ball until it holds a segment; then the nearest is inside 2r.
  std::vector<int32_t> near;
  for (double r = 1e-4 * bbox_diagonal_; near.empty() && r < 4 * bbox_diagonal_; r *= 4) segments_near(p, r, near);
  if (near.empty()) return best;
  for (int32_t s : near) {
    Vec3 c = closest_point_on_segment(p, vertex(boundary_segments_[2 * s]), vertex(boundary_segments_[2 * s + 1]));
    best = std::min(best, norm(c - p));
  }
  // The nearest segment may lie outside the first hit box: search the ball of that radius.
  near.clear();
  segments_near(p, best, near);
  for (int32_t s : near) {
    Vec3 c = closest_point_on_segment(p, vertex(boundary_segments_[2 * s]), vertex(boundary_segments_[2 * s + 1]));
    best = std::min(best, norm(c - p));
  }
  return best;
}

Vec3 closest_point_on_segment(Vec3 p, Vec3 a, Vec3 b) {
  Vec3 ab = b - a;
  double l2 = norm2(ab);
  double s = l2 > 0 ? dot(p - a, ab) / l2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return a + s * ab;
}

Vec3 closest_point_on_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  Vec3 ab = b - a, ac = c - a, ap = p - a;
  double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  Vec3 bp = p - b;
  double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  Vec3 cp = p - c;
  double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  double denom = 1.0 / (va + vb + vc);
  return a + (vb * denom) * ab + (vc * denom) * ac;
}

}  // namespace ninety
