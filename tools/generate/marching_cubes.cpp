// Marching cubes over a streamed grid; see marching_cubes.h for the contract.
//
// The case table is not the classic hand-written one (which cracks at
// ambiguous faces): it is derived once, at first use, from the cube's
// topology. For each of the 256 sign patterns and each resolution of the
// ambiguous faces, the contour segments on the six faces are chained into
// loops and every loop is triangulated by dynamic programming (best minimum
// angle on the edge midpoints) using only diagonals whose two end edges share
// no cube face. Such a diagonal belongs to exactly one cell, so no edge of the
// mesh can be claimed by more than two triangles. The few long loops (8, 9 or
// 12 edges, from three or more ambiguous faces) that admit no such
// triangulation are fanned around an extra vertex at the loop's centroid.
#include "generate/marching_cubes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace ninety::generate {

Grid Grid::cubic(const std::array<double, 3>& lo, const std::array<double, 3>& hi,
                 int resolution) {
  if (resolution < 1) throw std::invalid_argument("Grid::cubic: resolution must be >= 1");
  double longest = 0.0;
  for (int a = 0; a < 3; ++a) longest = std::max(longest, hi[a] - lo[a]);
  if (!(longest > 0.0) || !std::isfinite(longest))
    throw std::invalid_argument("Grid::cubic: empty or non-finite box");
  const double h = longest / resolution;
  Grid g;
  g.lo = lo;
  for (int a = 0; a < 3; ++a) {
    const double side = std::max(hi[a] - lo[a], 0.0);
    const int n = std::max(1, static_cast<int>(std::ceil(side / h - 1e-9)));
    g.cells[a] = n;
    g.hi[a] = lo[a] + n * h;
  }
  return g;
}

namespace {

// Empty-space skipping works on blocks of kBlock^3 cells, grouped into
// coarse blocks of kCoarse^3 blocks that are tested first.
constexpr int kBlock = 4;
constexpr int kCoarse = 4;

// ---------------------------------------------------------------------------
// Cube topology. Corner c has coordinates (c & 1, (c >> 1) & 1, (c >> 2) & 1).
// Edge e = 4 * axis + k runs along `axis` from corner edge_corner[e][0];
// face f = 2 * axis + side holds the corners whose `axis` coordinate is side.
struct Topology {
  int edge_corner[12][2];
  int edge_axis[12];
  int face_ccw[6][4];    // corners counter-clockwise seen from outside the cube
  int face_canon[6][4];  // the same corners in an order both adjacent cells share
  unsigned edge_faces[12];  // bit f: edge lies on face f
  unsigned ambiguous[256];  // bit f: face f has alternating signs in this case
};

int edge_between(const Topology& t, int c0, int c1) {
  for (int e = 0; e < 12; ++e) {
    if ((t.edge_corner[e][0] == c0 && t.edge_corner[e][1] == c1) ||
        (t.edge_corner[e][0] == c1 && t.edge_corner[e][1] == c0))
      return e;
  }
  throw std::logic_error("marching_cubes: corners not adjacent");
}

Topology make_topology() {
  Topology t{};
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    for (int k = 0; k < 4; ++k) {
      const int e = 4 * a + k;
      const int c0 = ((k & 1) << b) | (((k >> 1) & 1) << c);
      t.edge_corner[e][0] = c0;
      t.edge_corner[e][1] = c0 | (1 << a);
      t.edge_axis[e] = a;
    }
  }
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    for (int s = 0; s < 2; ++s) {
      const int f = 2 * a + s;
      // (b, c) = 00, 10, 11, 01 is counter-clockwise seen from +axis, because
      // e_b x e_c = e_a for cyclic (a, b, c).
      const int ub[4] = {0, 1, 1, 0}, uc[4] = {0, 0, 1, 1};
      for (int i = 0; i < 4; ++i) t.face_canon[f][i] = (s << a) | (ub[i] << b) | (uc[i] << c);
      for (int i = 0; i < 4; ++i)
        t.face_ccw[f][i] = s == 1 ? t.face_canon[f][i] : t.face_canon[f][(4 - i) % 4];
      for (int i = 0; i < 4; ++i)
        t.edge_faces[edge_between(t, t.face_ccw[f][i], t.face_ccw[f][(i + 1) % 4])] |= 1u << f;
    }
  }
  for (int cube = 0; cube < 256; ++cube) {
    for (int f = 0; f < 6; ++f) {
      const int* q = t.face_canon[f];
      const int s0 = (cube >> q[0]) & 1, s1 = (cube >> q[1]) & 1;
      const int s2 = (cube >> q[2]) & 1, s3 = (cube >> q[3]) & 1;
      if (s0 == s2 && s1 == s3 && s0 != s1) t.ambiguous[cube] |= 1u << f;
    }
  }
  return t;
}

// ---------------------------------------------------------------------------
// The case table: for index cube * 64 + face_bits, a list of triangles given
// as triples of cube edges (or kCenter + l: the centroid of fanned loop l).
// Bit i of `cube` is set when corner i is inside; bit f of face_bits is set
// when ambiguous face f joins its outside corners.
constexpr int kCenter = 12;
constexpr int kMaxCenters = 4;

struct CaseTable {
  Topology topo;
  std::vector<uint32_t> begin;  // 256 * 64 + 1 offsets into `tris`
  std::vector<int8_t> tris;
  std::vector<uint32_t> center_begin;  // 256 * 64 + 1 offsets into `centers`
  std::vector<int8_t> centers;         // per fanned loop: its length, then its edges
};

double min_angle(const double* p, const double* q, const double* r) {
  const double* v[3] = {p, q, r};
  double best = 4.0;
  for (int i = 0; i < 3; ++i) {
    const double* o = v[i];
    const double* a = v[(i + 1) % 3];
    const double* b = v[(i + 2) % 3];
    double da[3], db[3];
    for (int k = 0; k < 3; ++k) {
      da[k] = a[k] - o[k];
      db[k] = b[k] - o[k];
    }
    const double dot = da[0] * db[0] + da[1] * db[1] + da[2] * db[2];
    const double cx = da[1] * db[2] - da[2] * db[1];
    const double cy = da[2] * db[0] - da[0] * db[2];
    const double cz = da[0] * db[1] - da[1] * db[0];
    best = std::min(best, std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), dot));
  }
  return best;
}

// Triangulates one contour loop (cube edges in boundary order) into `out`;
// returns false when only a centroid fan is safe (nothing written then).
bool triangulate_loop(const Topology& t, const std::vector<int>& loop, std::vector<int8_t>& out) {
  const int m = static_cast<int>(loop.size());
  if (m == 3) {
    for (int e : loop) out.push_back(static_cast<int8_t>(e));
    return true;
  }
  std::vector<std::array<double, 3>> mid(m);
  for (int i = 0; i < m; ++i) {
    for (int k = 0; k < 3; ++k) {
      mid[i][k] = 0.5 * (((t.edge_corner[loop[i]][0] >> k) & 1) +
                         ((t.edge_corner[loop[i]][1] >> k) & 1));
    }
  }
  auto usable = [&](int i, int j) {  // polygon side, or a diagonal no other cell can make
    if (j == i + 1 || (i == 0 && j == m - 1)) return true;
    return (t.edge_faces[loop[i]] & t.edge_faces[loop[j]]) == 0;
  };
  const double kNone = -1.0;
  std::vector<double> score(static_cast<std::size_t>(m * m), kNone);
  std::vector<int> split(static_cast<std::size_t>(m * m), -1);
  for (int i = 0; i + 1 < m; ++i) score[i * m + i + 1] = 10.0;  // sides: no triangle yet
  for (int len = 2; len < m; ++len) {
    for (int i = 0; i + len < m; ++i) {
      const int j = i + len;
      if (!usable(i, j)) continue;
      for (int k = i + 1; k < j; ++k) {
        const double a = score[i * m + k], b = score[k * m + j];
        if (a < 0 || b < 0) continue;
        const double s = std::min({a, b, min_angle(mid[i].data(), mid[k].data(), mid[j].data())});
        if (s > score[i * m + j]) {
          score[i * m + j] = s;
          split[i * m + j] = k;
        }
      }
    }
  }
  if (score[m - 1] < 0) return false;
  std::vector<std::pair<int, int>> stack{{0, m - 1}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    if (j == i + 1) continue;
    const int k = split[i * m + j];
    out.push_back(static_cast<int8_t>(loop[i]));
    out.push_back(static_cast<int8_t>(loop[k]));
    out.push_back(static_cast<int8_t>(loop[j]));
    stack.push_back({i, k});
    stack.push_back({k, j});
  }
  return true;
}

void build_case(const Topology& t, int cube, unsigned face_bits, std::vector<int8_t>& out,
                std::vector<int8_t>& centers) {
  auto outside = [&](int corner) { return ((cube >> corner) & 1) == 0; };
  int next[12];
  std::fill(next, next + 12, -1);
  for (int f = 0; f < 6; ++f) {
    const int* q = t.face_ccw[f];
    int edge[4];
    bool crossing[4], start[4];
    int count = 0;
    for (int i = 0; i < 4; ++i) {
      edge[i] = edge_between(t, q[i], q[(i + 1) % 4]);
      crossing[i] = outside(q[i]) != outside(q[(i + 1) % 4]);
      start[i] = outside(q[i]) && !outside(q[(i + 1) % 4]);  // + to - going counter-clockwise
      count += crossing[i] ? 1 : 0;
    }
    if (count == 2) {
      int s = -1, e = -1;
      for (int i = 0; i < 4; ++i) {
        if (crossing[i] && start[i]) s = i;
        if (crossing[i] && !start[i]) e = i;
      }
      next[edge[s]] = edge[e];
    } else if (count == 4) {
      // Seen from outside, the surface keeps the outside region on its left.
      // Joining start i to end i+1 cuts off the inside corner between them
      // (outside corners connected); start i to end i-1 cuts off an outside one.
      const bool join_outside = ((face_bits >> f) & 1u) != 0;
      for (int i = 0; i < 4; ++i) {
        if (start[i]) next[edge[i]] = edge[join_outside ? (i + 1) % 4 : (i + 3) % 4];
      }
    }
  }
  bool used[12] = {};
  int fanned = 0;
  for (int e0 = 0; e0 < 12; ++e0) {
    if (next[e0] < 0 || used[e0]) continue;
    std::vector<int> loop;
    for (int e = e0; !used[e]; e = next[e]) {
      if (next[e] < 0) throw std::logic_error("marching_cubes: open contour");
      used[e] = true;
      loop.push_back(e);
    }
    if (triangulate_loop(t, loop, out)) continue;
    if (fanned == kMaxCenters) throw std::logic_error("marching_cubes: too many fanned loops");
    const int8_t center = static_cast<int8_t>(kCenter + fanned++);
    centers.push_back(static_cast<int8_t>(loop.size()));
    for (std::size_t i = 0; i < loop.size(); ++i) {
      centers.push_back(static_cast<int8_t>(loop[i]));
      out.push_back(static_cast<int8_t>(loop[i]));
      out.push_back(static_cast<int8_t>(loop[(i + 1) % loop.size()]));
      out.push_back(center);
    }
  }
}

const CaseTable& case_table() {
  static const CaseTable table = [] {
    CaseTable ct;
    ct.topo = make_topology();
    ct.begin.assign(256 * 64 + 1, 0);
    ct.center_begin.assign(256 * 64 + 1, 0);
    for (int cube = 0; cube < 256; ++cube) {
      for (unsigned bits = 0; bits < 64; ++bits) {
        const std::size_t idx = static_cast<std::size_t>(cube) * 64 + bits;
        ct.begin[idx] = static_cast<uint32_t>(ct.tris.size());
        ct.center_begin[idx] = static_cast<uint32_t>(ct.centers.size());
        if ((bits & ~ct.topo.ambiguous[cube]) == 0)
          build_case(ct.topo, cube, bits, ct.tris, ct.centers);
      }
    }
    ct.begin[256 * 64] = static_cast<uint32_t>(ct.tris.size());
    ct.center_begin[256 * 64] = static_cast<uint32_t>(ct.centers.size());
    return ct;
  }();
  return table;
}

// ---------------------------------------------------------------------------

struct Extractor {
  const ScalarField& field;
  const MarchingCubesOptions& opt;
  const CaseTable& table;
  int n[3];
  double lo[3];
  double h[3];
  std::size_t sx = 0;  // samples per row
  std::size_t plane = 0;
  int nb[3];

  std::vector<double> val[2];
  std::vector<int32_t> stamp;  // plane index a sample of the current plane buffer was evaluated for
  std::vector<int32_t> xe[2], ye[2], ze;
  int32_t plane_threshold[2] = {0, 0};
  int32_t layer_threshold = 0;
  int coarse_layer = -1;
  std::vector<uint8_t> coarse;  // activity of the coarse blocks of coarse_layer
  FlatMesh mesh;

  Extractor(const ScalarField& f, const Grid& g, const MarchingCubesOptions& o)
      : field(f), opt(o), table(case_table()) {
    for (int a = 0; a < 3; ++a) {
      n[a] = g.cells[a];
      lo[a] = g.lo[a];
      h[a] = (g.hi[a] - g.lo[a]) / g.cells[a];
      nb[a] = (n[a] + kBlock - 1) / kBlock;
    }
    sx = static_cast<std::size_t>(n[0]) + 1;
    plane = sx * (static_cast<std::size_t>(n[1]) + 1);
    for (int p = 0; p < 2; ++p) {
      val[p].assign(plane, 0.0);
      xe[p].assign(plane, -1);
      ye[p].assign(plane, -1);
    }
    ze.assign(plane, -1);
    stamp.assign(2 * plane, -1);
    if (opt.reserve_triangles > 0) {
      mesh.faces.reserve(3 * opt.reserve_triangles);
      const std::size_t nv = opt.reserve_triangles / 2 + 16;
      mesh.x.reserve(nv);
      mesh.y.reserve(nv);
      mesh.z.reserve(nv);
    }
  }

  // True when f provably keeps one sign on the closed cell range
  // [i0,i1]x[j0,j1]x[k0,k1] (|f(centre)| > L * half diagonal), so none of its
  // cells holds surface. With close_at_box an all-inside range touching the
  // grid boundary does not qualify: its boundary samples are forced outside.
  bool constant_sign(int i0, int i1, int j0, int j1, int k0, int k1) const {
    const double ex = (i1 - i0) * h[0], ey = (j1 - j0) * h[1], ez = (k1 - k0) * h[2];
    const double r = 0.5 * std::sqrt(ex * ex + ey * ey + ez * ez) * opt.lipschitz * (1.0 + 1e-6);
    const double fc = field(lo[0] + 0.5 * (i0 + i1) * h[0], lo[1] + 0.5 * (j0 + j1) * h[1],
                            lo[2] + 0.5 * (k0 + k1) * h[2]);
    const bool on_box = i0 == 0 || j0 == 0 || k0 == 0 || i1 == n[0] || j1 == n[1] || k1 == n[2];
    return fc > r || (fc < -r && !(opt.close_at_box && on_box));
  }

  // Block activity of one block layer: 0 when the block provably has no
  // sign change in its closed extent. Coarse blocks are tested first (their
  // closed extent holds those of their blocks); one coarse layer is cached.
  void activity(int bz, std::vector<uint8_t>& act) {
    const bool exists = bz >= 0 && bz < nb[2];
    act.assign(static_cast<std::size_t>(nb[0]) * nb[1], exists ? 1 : 0);
    if (!exists || !(opt.lipschitz > 0.0)) return;
    const int span = kBlock * kCoarse;
    const int ncx = (n[0] + span - 1) / span, ncy = (n[1] + span - 1) / span;
    const int cz = bz / kCoarse;
    if (cz != coarse_layer) {
      coarse_layer = cz;
      coarse.assign(static_cast<std::size_t>(ncx) * ncy, 0);
      const int k0 = cz * span, k1 = std::min(k0 + span, n[2]);
      for (int cy = 0; cy < ncy; ++cy) {
        for (int cx = 0; cx < ncx; ++cx) {
          const int i0 = cx * span, j0 = cy * span;
          coarse[static_cast<std::size_t>(cy) * ncx + cx] =
              constant_sign(i0, std::min(i0 + span, n[0]), j0, std::min(j0 + span, n[1]), k0, k1) ? 0 : 1;
        }
      }
    }
    const int k0 = bz * kBlock, k1 = std::min(k0 + kBlock, n[2]);
    for (int by = 0; by < nb[1]; ++by) {
      const int j0 = by * kBlock, j1 = std::min(j0 + kBlock, n[1]);
      for (int bx = 0; bx < nb[0]; ++bx) {
        const int i0 = bx * kBlock, i1 = std::min(i0 + kBlock, n[0]);
        const std::size_t b = static_cast<std::size_t>(by) * nb[0] + bx;
        if (!coarse[static_cast<std::size_t>(by / kCoarse) * ncx + bx / kCoarse]) {
          act[b] = 0;
        } else {
          act[b] = constant_sign(i0, i1, j0, j1, k0, k1) ? 0 : 1;
        }
      }
    }
  }

  // Samples plane p wherever a block marked in `mask` touches it.
  void sample_plane(int p, const std::vector<uint8_t>& mask) {
    const int buf = p & 1;
    double* v = val[buf].data();
    int32_t* st = stamp.data() + buf * plane;
    const double z = lo[2] + p * h[2];
    const bool z_face = p == 0 || p == n[2];
    for (int by = 0; by < nb[1]; ++by) {
      for (int bx = 0; bx < nb[0]; ++bx) {
        if (!mask[static_cast<std::size_t>(by) * nb[0] + bx]) continue;
        const int j1 = std::min(by * kBlock + kBlock, n[1]);
        const int i1 = std::min(bx * kBlock + kBlock, n[0]);
        for (int j = by * kBlock; j <= j1; ++j) {
          const double y = lo[1] + j * h[1];
          const std::size_t row = static_cast<std::size_t>(j) * sx;
          for (int i = bx * kBlock; i <= i1; ++i) {
            const std::size_t s = row + i;
            if (st[s] == p) continue;
            st[s] = p;
            double f = field(lo[0] + i * h[0], y, z);
            if (!(f < 0.0)) f = std::isnan(f) ? 0.0 : f;  // NaN counts as outside
            if (opt.close_at_box && f < 0.0 &&
                (z_face || i == 0 || j == 0 || i == n[0] || j == n[1]))
              f = 0.0;
            v[s] = f;
          }
        }
      }
    }
  }

  int32_t new_vertex(double px, double py, double pz) {
    if (mesh.x.size() >= static_cast<std::size_t>(std::numeric_limits<int32_t>::max()))
      throw std::length_error("marching_cubes: more than 2^31 vertices");
    mesh.add_vertex(px, py, pz);
    return static_cast<int32_t>(mesh.x.size() - 1);
  }

  void process_layer(int k, const std::vector<uint8_t>& act) {
    const Topology& t = table.topo;
    const int bot = k & 1, top = (k + 1) & 1;
    const double* vb = val[bot].data();
    const double* vt = val[top].data();
    const double clamp = std::clamp(opt.edge_clamp, 0.0, 0.5);
    for (int by = 0; by < nb[1]; ++by) {
      for (int bx = 0; bx < nb[0]; ++bx) {
        if (!act[static_cast<std::size_t>(by) * nb[0] + bx]) continue;
        const int j1 = std::min(by * kBlock + kBlock, n[1]);
        const int i1 = std::min(bx * kBlock + kBlock, n[0]);
        for (int j = by * kBlock; j < j1; ++j) {
          for (int i = bx * kBlock; i < i1; ++i) {
            const std::size_t s = static_cast<std::size_t>(j) * sx + i;
            double v[8];
            v[0] = vb[s];
            v[1] = vb[s + 1];
            v[2] = vb[s + sx];
            v[3] = vb[s + sx + 1];
            v[4] = vt[s];
            v[5] = vt[s + 1];
            v[6] = vt[s + sx];
            v[7] = vt[s + sx + 1];
            unsigned cube = 0;
            for (int c = 0; c < 8; ++c) cube |= (v[c] < 0.0 ? 1u : 0u) << c;
            if (cube == 0 || cube == 255) continue;
            unsigned bits = 0;
            for (unsigned amb = t.ambiguous[cube]; amb != 0; amb &= amb - 1) {
              int f = 0;
              while (((amb >> f) & 1u) == 0) ++f;
              const int* q = t.face_canon[f];
              const double d02 = v[q[0]] * v[q[2]], d13 = v[q[1]] * v[q[3]];
              // Asymptotic decider: outside corners are joined through the face
              // iff the bilinear saddle value is >= 0, i.e. iff the product on
              // the outside diagonal is at least the one on the inside diagonal.
              const bool outside_diag_02 = v[q[0]] >= 0.0;
              const bool join = outside_diag_02 ? d02 >= d13 : d13 >= d02;
              if (join) bits |= 1u << f;
            }
            const std::size_t idx = static_cast<std::size_t>(cube) * 64 + bits;
            int32_t vid[kCenter + kMaxCenters];
            std::fill(vid, vid + kCenter + kMaxCenters, -1);
            auto edge_vertex = [&](int e) {
              if (vid[e] >= 0) return vid[e];
              const int c0 = t.edge_corner[e][0];
              const int a = t.edge_axis[e];
              const int dx = c0 & 1, dy = (c0 >> 1) & 1, dz = (c0 >> 2) & 1;
              int32_t* slot;
              int32_t threshold;
              if (a == 0) {
                slot = &xe[(k + dz) & 1][s + dy * sx];
                threshold = plane_threshold[(k + dz) & 1];
              } else if (a == 1) {
                slot = &ye[(k + dz) & 1][s + dx];
                threshold = plane_threshold[(k + dz) & 1];
              } else {
                slot = &ze[s + dy * sx + dx];
                threshold = layer_threshold;
              }
              if (*slot < threshold) {
                const double f0 = v[c0], f1 = v[t.edge_corner[e][1]];
                double tt = f0 / (f0 - f1);
                if (std::isnan(tt)) tt = 0.5;  // infinite field values at both ends
                tt = std::clamp(tt, clamp, 1.0 - clamp);
                double px = lo[0] + (i + dx) * h[0];
                double py = lo[1] + (j + dy) * h[1];
                double pz = lo[2] + (k + dz) * h[2];
                if (a == 0) px += tt * h[0];
                if (a == 1) py += tt * h[1];
                if (a == 2) pz += tt * h[2];
                *slot = new_vertex(px, py, pz);
              }
              return vid[e] = *slot;
            };
            int fanned = 0;
            for (uint32_t p = table.center_begin[idx]; p < table.center_begin[idx + 1];) {
              const int len = table.centers[p++];
              double cx = 0, cy = 0, cz = 0;
              for (int m = 0; m < len; ++m) {
                const int32_t w = edge_vertex(table.centers[p++]);
                cx += mesh.x[w];
                cy += mesh.y[w];
                cz += mesh.z[w];
              }
              vid[kCenter + fanned++] = new_vertex(cx / len, cy / len, cz / len);
            }
            for (uint32_t p = table.begin[idx]; p < table.begin[idx + 1]; p += 3) {
              mesh.add_face(edge_vertex(table.tris[p]), edge_vertex(table.tris[p + 1]),
                            edge_vertex(table.tris[p + 2]));
            }
          }
        }
      }
    }
    if (mesh.faces.size() / 3 >= static_cast<std::size_t>(std::numeric_limits<int32_t>::max()))
      throw std::length_error("marching_cubes: more than 2^31 triangles");
  }

  void run() {
    std::vector<uint8_t> act_cur, act_next, mask;
    activity(0, act_cur);
    for (int k = 0; k < n[2]; ++k) {
      const int bz = k / kBlock;
      if (k % kBlock == 0) {
        if (k > 0) act_cur.swap(act_next);
        activity(bz + 1, act_next);
      }
      const int32_t start = static_cast<int32_t>(mesh.x.size());
      if (k == 0) {
        plane_threshold[0] = start;
        sample_plane(0, act_cur);
      }
      plane_threshold[(k + 1) & 1] = start;
      layer_threshold = start;
      // Plane k+1 is shared with the next block layer when it closes this one.
      if ((k + 1) % kBlock == 0 && k + 1 < n[2]) {
        mask = act_cur;
        for (std::size_t b = 0; b < mask.size(); ++b) mask[b] |= act_next[b];
        sample_plane(k + 1, mask);
      } else {
        sample_plane(k + 1, act_cur);
      }
      process_layer(k, act_cur);
    }
  }
};

}  // namespace

FlatMesh marching_cubes(const ScalarField& field, const Grid& grid,
                        const MarchingCubesOptions& options) {
  if (!field) throw std::invalid_argument("marching_cubes: empty field");
  for (int a = 0; a < 3; ++a) {
    if (grid.cells[a] < 1)
      throw std::invalid_argument("marching_cubes: grid needs >= 1 cell per axis");
    if (!(grid.hi[a] > grid.lo[a]) || !std::isfinite(grid.hi[a] - grid.lo[a]))
      throw std::invalid_argument("marching_cubes: grid box is empty or not finite");
  }
  const double samples = (grid.cells[0] + 1.0) * (grid.cells[1] + 1.0);
  if (samples > 1e9) throw std::invalid_argument("marching_cubes: grid plane too large");
  Extractor ex(field, grid, options);
  ex.run();
  return std::move(ex.mesh);
}

}  // namespace ninety::generate
