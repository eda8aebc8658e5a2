// Bowyer-Watson Delaunay triangulation; see delaunay_2d.h.
#include "generate/delaunay_2d.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace ninety::generate {

namespace {

// Position along a Hilbert curve over a 2^16 x 2^16 grid (insertion locality).
uint64_t hilbert_index(uint32_t x, uint32_t y) {
  const uint32_t n = 1u << 16;
  uint64_t d = 0;
  for (uint32_t s = n / 2; s > 0; s /= 2) {
    const uint32_t rx = (x & s) ? 1u : 0u, ry = (y & s) ? 1u : 0u;
    d += static_cast<uint64_t>(s) * s * ((3u * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        x = n - 1 - x;
        y = n - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

class Triangulator {
 public:
  Triangulator(const std::vector<double>& x, const std::vector<double>& y) : n_(x.size()) {
    px_.assign(x.begin(), x.end());
    py_.assign(y.begin(), y.end());
    double lox = std::numeric_limits<double>::max(), loy = lox;
    double hix = -lox, hiy = -lox;
    for (std::size_t i = 0; i < n_; ++i) {
      lox = std::min(lox, x[i]);
      hix = std::max(hix, x[i]);
      loy = std::min(loy, y[i]);
      hiy = std::max(hiy, y[i]);
    }
    lo_[0] = lox;
    lo_[1] = loy;
    span_ = std::max({hix - lox, hiy - loy, 1e-300});
    const double cx = 0.5 * (lox + hix), cy = 0.5 * (loy + hiy), r = 20.0 * span_;
    // Super triangle far outside the points: indices n, n+1, n+2.
    px_.push_back(cx - r);
    py_.push_back(cy - r);
    px_.push_back(cx + r);
    py_.push_back(cy - r);
    px_.push_back(cx);
    py_.push_back(cy + r);
    const auto s = static_cast<int32_t>(n_);
    new_triangle(s, s + 1, s + 2, -1, -1, -1);
  }

  void run() {
    // Sort keys: Hilbert position (32 bits) above the point index (32 bits).
    std::vector<uint64_t> order(n_);
    const double scale = 65535.0 / span_;
    for (std::size_t i = 0; i < n_; ++i) {
      const auto hx = static_cast<uint32_t>(std::clamp((px_[i] - lo_[0]) * scale, 0.0, 65535.0));
      const auto hy = static_cast<uint32_t>(std::clamp((py_[i] - lo_[1]) * scale, 0.0, 65535.0));
      order[i] = (hilbert_index(hx, hy) << 32) | static_cast<uint64_t>(i);
    }
    std::sort(order.begin(), order.end());
    tri_.reserve(2 * n_ + 8);
    for (uint64_t item : order) insert(static_cast<int32_t>(item & 0xffffffffu));
  }

  std::vector<int32_t> result() const {
    std::vector<int32_t> out;
    out.reserve(6 * n_);
    const auto n = static_cast<int32_t>(n_);
    for (const Tri& t : tri_) {
      if (t.dead || t.v[0] >= n || t.v[1] >= n || t.v[2] >= n) continue;
      out.insert(out.end(), t.v.begin(), t.v.end());
    }
    return out;
  }

 private:
  struct Tri {
    std::array<int32_t, 3> v;
    std::array<int32_t, 3> nbr;  // neighbour across the edge opposite v[i]
    uint32_t mark = 0;
    bool dead = false;
  };

  // Side of (x, y) relative to the directed line a -> b (> 0: left). Always
  // evaluated from the endpoint with the smaller index, so the two triangles
  // sharing an edge get exactly opposite answers (no walk can cycle on them).
  double orient_p(int32_t a, int32_t b, double x, double y) const {
    if (a > b) return -orient_p(b, a, x, y);
    return (px_[b] - px_[a]) * (y - py_[a]) - (py_[b] - py_[a]) * (x - px_[a]);
  }
  // > 0 when (x, y) is inside the circumcircle of counter-clockwise t.
  double incircle(const Tri& t, double x, double y) const {
    const double adx = px_[t.v[0]] - x, ady = py_[t.v[0]] - y;
    const double bdx = px_[t.v[1]] - x, bdy = py_[t.v[1]] - y;
    const double cdx = px_[t.v[2]] - x, cdy = py_[t.v[2]] - y;
    return (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
           (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
           (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
  }

  int32_t new_triangle(int32_t a, int32_t b, int32_t c, int32_t na, int32_t nb, int32_t nc) {
    Tri t;
    t.v = {a, b, c};
    t.nbr = {na, nb, nc};
    if (!free_.empty()) {
      const int32_t id = free_.back();
      free_.pop_back();
      tri_[id] = t;
      return id;
    }
    tri_.push_back(t);
    return static_cast<int32_t>(tri_.size() - 1);
  }

  // Walks from `last_` to a triangle containing (x, y) (on its closure).
  int32_t locate(double x, double y) {
    int32_t t = last_;
    if (t < 0 || tri_[t].dead) {
      t = 0;
      while (tri_[t].dead) ++t;
    }
    uint32_t turn = 0;
    for (std::size_t steps = 0; steps < 4 * tri_.size() + 16; ++steps) {
      const Tri& cur = tri_[t];
      int32_t next = -1;
      for (int k = 0; k < 3; ++k) {
        const int i = static_cast<int>((turn + static_cast<uint32_t>(k)) % 3);
        if (orient_p(cur.v[(i + 1) % 3], cur.v[(i + 2) % 3], x, y) < 0.0 && cur.nbr[i] >= 0) {
          next = cur.nbr[i];
          break;
        }
      }
      ++turn;
      if (next < 0) return t;
      t = next;
    }
    throw std::logic_error("delaunay_2d: point location did not terminate");
  }

  struct Border {
    int32_t a, b, outside;  // cavity edge a -> b (counter-clockwise), triangle beyond
  };

  // Collects the border of the marked cavity; false if it is not a
  // triangulated disk that is star-shaped from (x, y).
  bool border_of(const std::vector<int32_t>& cavity, double x, double y, std::vector<Border>& border,
                 int32_t* bad_outside) const {
    border.clear();
    *bad_outside = -1;
    for (int32_t c : cavity) {
      const Tri& t = tri_[c];
      for (int i = 0; i < 3; ++i) {
        const int32_t o = t.nbr[i];
        if (o >= 0 && tri_[o].mark == stamp_) continue;
        const int32_t a = t.v[(i + 1) % 3], b = t.v[(i + 2) % 3];
        if (!(orient_p(a, b, x, y) > 0.0)) {
          *bad_outside = o;
          return false;
        }
        border.push_back({a, b, o});
      }
    }
    return border.size() == cavity.size() + 2;
  }

  void insert(int32_t p) {
    const double x = px_[p], y = py_[p];
    const int32_t t0 = locate(x, y);
    ++stamp_;
    cavity_.clear();
    cavity_.push_back(t0);
    tri_[t0].mark = stamp_;
    for (std::size_t head = 0; head < cavity_.size(); ++head) {
      const Tri& t = tri_[cavity_[head]];
      for (int i = 0; i < 3; ++i) {
        const int32_t o = t.nbr[i];
        if (o < 0 || tri_[o].mark == stamp_) continue;
        if (incircle(tri_[o], x, y) > 0.0) {
          tri_[o].mark = stamp_;
          cavity_.push_back(o);
        }
      }
    }
    // Rounding can make the cavity non-star-shaped: grow it over offending
    // edges a few times, else fall back to the triangle(s) holding p.
    int32_t bad = -1;
    bool ok = border_of(cavity_, x, y, border_, &bad);
    for (int repair = 0; !ok && bad >= 0 && repair < 8; ++repair) {
      tri_[bad].mark = stamp_;
      cavity_.push_back(bad);
      ok = border_of(cavity_, x, y, border_, &bad);
    }
    if (!ok) {
      ++stamp_;
      cavity_.assign(1, t0);
      tri_[t0].mark = stamp_;
      // p on an edge of t0: take the neighbour across it as well.
      for (int i = 0; i < 3; ++i) {
        const Tri& t = tri_[t0];
        if (!(orient_p(t.v[(i + 1) % 3], t.v[(i + 2) % 3], x, y) > 0.0) && t.nbr[i] >= 0) {
          tri_[t.nbr[i]].mark = stamp_;
          cavity_.push_back(t.nbr[i]);
          break;
        }
      }
      if (!border_of(cavity_, x, y, border_, &bad))
        throw std::logic_error("delaunay_2d: cannot insert a point (duplicate or non-finite input?)");
    }
    for (int32_t c : cavity_) {
      tri_[c].dead = true;
      free_.push_back(c);
    }
    // Fan from p: triangle (a, b, p) per border edge; link the fan by the
    // border edge's start vertex.
    fan_.clear();
    for (const Border& e : border_) {
      const int32_t id = new_triangle(e.a, e.b, p, -1, -1, e.outside);
      if (e.outside >= 0) {
        Tri& o = tri_[e.outside];
        for (int i = 0; i < 3; ++i) {
          if (o.v[(i + 1) % 3] == e.b && o.v[(i + 2) % 3] == e.a) o.nbr[i] = id;
        }
      }
      fan_.push_back({e.a, id});
    }
    std::sort(fan_.begin(), fan_.end());
    for (const auto& [a, id] : fan_) {
      (void)a;
      Tri& t = tri_[id];
      // Across edge (b, p), opposite v[0] = a: the fan triangle starting at b.
      const auto it = std::lower_bound(fan_.begin(), fan_.end(), std::make_pair(t.v[1], INT32_MIN));
      t.nbr[0] = it->second;
      tri_[it->second].nbr[1] = id;  // its edge (p, b) is opposite its v[1]
    }
    last_ = fan_.front().second;
  }

  std::size_t n_;
  std::vector<double> px_, py_;
  double lo_[2] = {0, 0};
  double span_ = 1.0;
  std::vector<Tri> tri_;
  std::vector<int32_t> free_, cavity_;
  std::vector<Border> border_;
  std::vector<std::pair<int32_t, int32_t>> fan_;
  uint32_t stamp_ = 0;
  int32_t last_ = 0;
};

}  // namespace

std::vector<int32_t> delaunay_2d(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("delaunay_2d: x and y differ in length");
  if (x.size() > static_cast<std::size_t>(std::numeric_limits<int32_t>::max() / 8))
    throw std::invalid_argument("delaunay_2d: too many points");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw std::invalid_argument("delaunay_2d: non-finite point");
  }
  if (x.size() < 3) return {};
  Triangulator t(x, y);
  t.run();
  return t.result();
}

}  // namespace ninety::generate
