// Cutting voids out of the corner table and re-filling them (see void_region.h).
#include "kernels/void_region.h"

#include <algorithm>

namespace ninety {

Vec3 face_normal(const CornerMesh& mesh, int32_t t) {
  Vec3 a = position(mesh, mesh.V[3 * t]), b = position(mesh, mesh.V[3 * t + 1]), c = position(mesh, mesh.V[3 * t + 2]);
  return normalized(cross(b - a, c - a));
}

void vertex_star(const CornerMesh& mesh, int32_t v, std::vector<int32_t>& faces) {
  thread_local std::vector<int32_t> corners;  // scratch: no allocation per call
  mesh.corners_around(v, corners);
  faces.clear();
  for (int32_t c : corners) faces.push_back(CornerMesh::face_of(c));
}

void edge_star(const CornerMesh& mesh, int32_t u, int32_t v, std::vector<int32_t>& faces) {
  thread_local std::vector<int32_t> star_v;  // scratch: no allocation per call
  vertex_star(mesh, u, faces);
  vertex_star(mesh, v, star_v);
  for (int32_t t : star_v)
    if (std::find(faces.begin(), faces.end(), t) == faces.end()) faces.push_back(t);
}

namespace {

// A void's boundary edge from -> to, with the corner across it (-1 on the
// mesh boundary) and the unit normal of the removed triangle on it.
struct RingEdgeUse {
  int32_t from, to, outside;
  Vec3 normal;
};

// Orders the void's boundary edges into out's ring, starting at edges[0];
// false when they do not form one simple cycle.
bool walk_ring(const std::vector<RingEdgeUse>& edges, VoidRegion& out) {
  const std::size_t k = edges.size();
  if (k < 3) return false;
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = i + 1; j < k; ++j)
      if (edges[i].from == edges[j].from) return false;  // the ring touches itself

  std::size_t cur = 0;
  for (std::size_t step = 0; step < k; ++step) {
    out.ring.push_back(edges[cur].from);
    out.outside.push_back(edges[cur].outside);
    out.inner_normal.push_back(edges[cur].normal);
    std::size_t nxt = k;
    for (std::size_t j = 0; j < k; ++j)
      if (edges[j].from == edges[cur].to) nxt = j;
    if (nxt == k) return false;
    cur = nxt;
    if (cur == 0 && step + 1 < k) return false;  // more than one boundary cycle
  }
  return cur == 0;
}

void clear_void(VoidRegion& out) {
  out.interior.clear();
  out.ring.clear();
  out.outside.clear();
  out.inner_normal.clear();
  out.closed = true;
}

}  // namespace

bool build_closed_void(const CornerMesh& mesh, const std::vector<int32_t>& faces, VoidRegion& out) {
  out.faces = faces;
  clear_void(out);
  auto in_set = [&](int32_t t) { return std::find(faces.begin(), faces.end(), t) != faces.end(); };

  thread_local std::vector<RingEdgeUse> edges;  // scratch: no allocation per call
  edges.clear();
  for (int32_t t : faces) {
    Vec3 n = face_normal(mesh, t);
    for (int k = 0; k < 3; ++k) {
      int32_t c = 3 * t + k, o = mesh.O[c];
      if (o < 0 || !in_set(CornerMesh::face_of(o)))
        edges.push_back({mesh.V[CornerMesh::next(c)], mesh.V[CornerMesh::prev(c)], o, n});
    }
  }
  if (!walk_ring(edges, out)) return false;
  const std::size_t k = edges.size();

  for (int32_t t : faces)
    for (int j = 0; j < 3; ++j) {
      int32_t v = mesh.V[3 * t + j];
      if (std::find(out.ring.begin(), out.ring.end(), v) == out.ring.end() &&
          std::find(out.interior.begin(), out.interior.end(), v) == out.interior.end())
        out.interior.push_back(v);
    }
  // A disk has F = k + 2n - 2 triangles.
  if (faces.size() != k + 2 * out.interior.size() - 2) return false;
  for (int32_t v : out.interior)
    if (mesh.is_pinned(v)) return false;
  // Nor may an edge inside the void be one the output keeps (a seam of the
  // repair, a feature edge).
  if (!mesh.pinned.empty())
    for (int32_t t : faces)
      for (int j = 0; j < 3; ++j) {
        const int32_t o = mesh.O[3 * t + j];
        if (o >= 0 && in_set(CornerMesh::face_of(o)) &&
            mesh.edge_is_kept(mesh.V[CornerMesh::next(3 * t + j)], mesh.V[CornerMesh::prev(3 * t + j)]))
          return false;
      }

  // Each ring vertex keeps (its triangles - removed ones + 2): at least 3 inside the mesh.
  for (int32_t b : out.ring) {
    int32_t removed = 0;
    for (int32_t t : faces)
      for (int j = 0; j < 3; ++j) removed += (mesh.V[3 * t + j] == b);
    int32_t after = mesh.valence(b, removed + 1) - removed + 2;
    if (after < 3 && !mesh.is_boundary_vertex(b)) return false;
  }
  return true;
}

bool build_star_void(const CornerMesh& mesh, int32_t v, VoidRegion& out) {
  if (mesh.is_pinned(v)) return false;
  thread_local std::vector<int32_t> corners;  // scratch: no allocation per call
  mesh.corners_around(v, corners);
  out.faces.clear();
  for (int32_t c : corners) out.faces.push_back(CornerMesh::face_of(c));
  // Each star triangle's edge across from v is on the ring; its other two
  // edges join it to the next triangles round v. Where the star is not
  // that plain (v on the boundary, a triangle twice, a ring edge whose
  // outside triangle is in the star too) the general builder decides.
  const std::size_t k = corners.size();
  bool plain = k >= 3;
  for (std::size_t i = 0; i < k && plain; ++i) {
    const int32_t c = corners[i];
    plain = mesh.O[CornerMesh::next(c)] >= 0 && mesh.O[CornerMesh::prev(c)] >= 0;
    const int32_t o = mesh.O[c];
    for (std::size_t j = 0; j < k && plain; ++j)
      plain = (j <= i || out.faces[j] != out.faces[i]) && (o < 0 || CornerMesh::face_of(o) != out.faces[j]);
  }
  if (!plain) {
    thread_local std::vector<int32_t> star;
    star = out.faces;
    return build_closed_void(mesh, star, out);
  }
  clear_void(out);
  // The general builder's boundary edges, in the same order: one per
  // triangle, in star order.
  thread_local std::vector<RingEdgeUse> edges;
  edges.clear();
  for (std::size_t i = 0; i < k; ++i) {
    const int32_t c = corners[i];
    edges.push_back({mesh.V[CornerMesh::next(c)], mesh.V[CornerMesh::prev(c)], mesh.O[c], face_normal(mesh, out.faces[i])});
  }
  if (!walk_ring(edges, out)) return false;
  // v is the one vertex inside, and the count of a disk holds. A ring
  // vertex keeps its valence, which is at least 3: its two ring
  // neighbours differ (a simple ring of 3 or more) and so do its two
  // triangles with v, so round an interior vertex there is a third.
  out.interior.push_back(v);
  return true;
}

bool build_boundary_fan(const CornerMesh& mesh, int32_t v, VoidRegion& out) {
  if (mesh.is_pinned(v)) return false;
  std::vector<int32_t> corners;
  mesh.corners_around(v, corners);
  if (corners.empty() || mesh.O[CornerMesh::prev(corners.front())] >= 0) return false;
  out.faces.clear();
  out.ring.clear();
  out.outside.clear();
  out.inner_normal.clear();
  out.interior.assign(1, v);
  out.closed = false;
  for (int32_t c : corners) {
    int32_t t = CornerMesh::face_of(c);
    out.faces.push_back(t);
    out.ring.push_back(mesh.V[CornerMesh::next(c)]);
    out.outside.push_back(mesh.O[c]);
    out.inner_normal.push_back(face_normal(mesh, t));
  }
  out.ring.push_back(mesh.V[CornerMesh::prev(corners.back())]);
  return true;
}

bool refill_shrinks_small_component(const CornerMesh& mesh, const VoidRegion& region) {
  if (!region.closed || region.ring.size() + 1 >= kSmallestClosedComponent) return false;
  // The whole component when the ring's vertices have no neighbour outside
  // the ring and the removed vertices (read: two edges from those).
  thread_local std::vector<int32_t> corners;
  auto in_void = [&](int32_t v) {
    return std::find(region.ring.begin(), region.ring.end(), v) != region.ring.end() ||
           std::find(region.interior.begin(), region.interior.end(), v) != region.interior.end();
  };
  for (int32_t r : region.ring) {
    mesh.corners_around(r, corners);
    for (int32_t c : corners)
      if (!in_void(mesh.V[CornerMesh::next(c)]) || !in_void(mesh.V[CornerMesh::prev(c)])) return false;
  }
  return true;
}

int32_t refill_void(CornerMesh& mesh, const VoidRegion& region, Vec3 p, SlotAllocator& slots) {
  for (int32_t t : region.faces) slots.release_face(t);
  for (int32_t v : region.interior) slots.release_vertex(v);
  const int32_t pv = slots.take_vertex();
  mesh.x[pv] = p.x;
  mesh.y[pv] = p.y;
  mesh.z[pv] = p.z;
  const int32_t m = region.edges();
  std::vector<int32_t> nf(m);
  for (int32_t i = 0; i < m; ++i) nf[i] = slots.take_face();
  for (int32_t i = 0; i < m; ++i) {
    const int32_t t = nf[i];
    mesh.V[3 * t] = region.ring[i];
    mesh.V[3 * t + 1] = region.ring[region.ring_next(i)];
    mesh.V[3 * t + 2] = pv;
    // The corner at p faces the ring edge; link it with the triangle outside.
    mesh.O[3 * t + 2] = region.outside[i];
    if (region.outside[i] >= 0) mesh.O[region.outside[i]] = 3 * t + 2;
    // The corner at ring[i] faces (ring[i+1], p), shared with the next new triangle.
    if (region.closed || i + 1 < m) {
      const int32_t u = nf[(i + 1) % m];
      mesh.O[3 * t] = 3 * u + 1;
      mesh.O[3 * u + 1] = 3 * t;
    } else {
      mesh.O[3 * t] = -1;
    }
    if (!region.closed && i == 0) mesh.O[3 * t + 1] = -1;
    mesh.vertex_corner[region.ring[i]] = 3 * t;
  }
  if (!region.closed) mesh.vertex_corner[region.ring.back()] = 3 * nf[m - 1] + 1;
  mesh.vertex_corner[pv] = 3 * nf[0] + 2;
  return pv;
}

}  // namespace ninety
