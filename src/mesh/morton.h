// Morton (Z-order) keys: a point's cell in a cube of 2^21 cells a side, its
// three cell coordinates' bits interleaved, so sorting by key walks space
// along a Z curve and neighbours in space mostly end up near in the order.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace ninety {

// The low 21 bits of x spread to every third bit.
inline uint64_t morton_spread_bits(uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffull;
  x = (x | x << 16) & 0x1f0000ff0000ffull;
  x = (x | x << 8) & 0x100f00f00f00f00full;
  x = (x | x << 4) & 0x10c30c30c30c30c3ull;
  x = (x | x << 2) & 0x1249249249249249ull;
  return x;
}

// The cube: its low corner and its cells per unit length.
struct MortonGrid {
  double lo[3] = {0, 0, 0};
  double scale = 0;

  static constexpr double kCells = static_cast<double>((1 << 21) - 1);

  // The grid over a box [lo, hi] (its longest side spans every cell).
  static MortonGrid over(const double lo[3], const double hi[3]) {
    MortonGrid g;
    std::copy(lo, lo + 3, g.lo);
    const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 0.0});
    g.scale = extent > 0 ? kCells / extent : 0.0;
    return g;
  }

  // The grid over the box of n points; point(i) writes point i's three
  // coordinates into its argument.
  template <class Point>
  static MortonGrid over_points(std::size_t n, const Point& point) {
    double lo[3], hi[3];
    std::fill(lo, lo + 3, std::numeric_limits<double>::infinity());
    std::fill(hi, hi + 3, -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < n; ++i) {
      double p[3];
      point(i, p);
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
    }
    return over(lo, hi);
  }

  uint64_t key(double x, double y, double z) const {
    const double p[3] = {x, y, z};
    uint64_t key = 0;
    for (int k = 0; k < 3; ++k) {
      const double cell = std::clamp((p[k] - lo[k]) * scale, 0.0, kCells);
      key |= morton_spread_bits(static_cast<uint64_t>(cell)) << k;
    }
    return key;
  }
};

}  // namespace ninety
