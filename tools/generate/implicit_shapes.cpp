// The implicit test shapes and the resolution search; see implicit_shapes.h.
// All fields are 1-Lipschitz signed distances or close to it (the gyroid term
// is scaled by its frequency), so marching cubes can skip empty space.
#include "generate/implicit_shapes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "generate/rng.h"
#include "mesh/degrees.h"

namespace ninety::generate {

namespace {

struct Rotation {
  double m[3][3];  // world = m * local
};

// A uniformly random rotation (Shoemake's unit quaternion).
Rotation random_rotation(Rng& rng) {
  const double u1 = rng.u01(), u2 = rng.u01(), u3 = rng.u01();
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const double w = a * std::sin(2 * kPi * u2), x = a * std::cos(2 * kPi * u2);
  const double y = b * std::sin(2 * kPi * u3), z = b * std::cos(2 * kPi * u3);
  Rotation r{};
  r.m[0][0] = 1 - 2 * (y * y + z * z);
  r.m[0][1] = 2 * (x * y - z * w);
  r.m[0][2] = 2 * (x * z + y * w);
  r.m[1][0] = 2 * (x * y + z * w);
  r.m[1][1] = 1 - 2 * (x * x + z * z);
  r.m[1][2] = 2 * (y * z - x * w);
  r.m[2][0] = 2 * (x * z - y * w);
  r.m[2][1] = 2 * (y * z + x * w);
  r.m[2][2] = 1 - 2 * (x * x + y * y);
  return r;
}

ImplicitShape sphere(Rng& rng) {
  const double cx = rng.uniform(-0.05, 0.05), cy = rng.uniform(-0.05, 0.05),
               cz = rng.uniform(-0.05, 0.05);
  ImplicitShape s;
  s.field = [cx, cy, cz](double x, double y, double z) {
    x -= cx;
    y -= cy;
    z -= cz;
    return std::sqrt(x * x + y * y + z * z) - 1.0;
  };
  s.lipschitz = 1.0;
  s.lo = {-1.12, -1.12, -1.12};
  s.hi = {1.12, 1.12, 1.12};
  return s;
}

ImplicitShape torus(Rng& rng) {
  const double major = 1.0, minor = 0.35;
  const Rotation r = random_rotation(rng);
  ImplicitShape s;
  s.field = [r, major, minor](double x, double y, double z) {
    // local = m^T * world
    const double lx = r.m[0][0] * x + r.m[1][0] * y + r.m[2][0] * z;
    const double ly = r.m[0][1] * x + r.m[1][1] * y + r.m[2][1] * z;
    const double lz = r.m[0][2] * x + r.m[1][2] * y + r.m[2][2] * z;
    const double q = std::sqrt(lx * lx + ly * ly) - major;
    return std::sqrt(q * q + lz * lz) - minor;
  };
  s.lipschitz = 1.0;
  for (int a = 0; a < 3; ++a) {
    const double axis = r.m[a][2];  // component a of the torus axis
    const double half = major * std::sqrt(std::max(0.0, 1.0 - axis * axis)) + minor + 0.06;
    s.lo[a] = -half;
    s.hi[a] = half;
  }
  return s;
}

// Smooth union (log-sum-exp soft minimum) of sphere distances: a convex
// combination of unit gradients, hence 1-Lipschitz.
ImplicitShape blobs(Rng& rng) {
  struct Ball {
    double x, y, z, r;
  };
  const int count = 5 + static_cast<int>(rng.below(4));
  std::vector<Ball> balls;
  while (static_cast<int>(balls.size()) < count) {
    const double x = rng.uniform(-0.6, 0.6), y = rng.uniform(-0.6, 0.6), z = rng.uniform(-0.6, 0.6);
    if (x * x + y * y + z * z > 0.36) continue;
    balls.push_back({x, y, z, rng.uniform(0.22, 0.38)});
  }
  const double k = 0.08;  // blend width
  ImplicitShape s;
  s.lo = {1e9, 1e9, 1e9};
  s.hi = {-1e9, -1e9, -1e9};
  for (const Ball& b : balls) {
    const double c[3] = {b.x, b.y, b.z};
    for (int a = 0; a < 3; ++a) {
      s.lo[a] = std::min(s.lo[a], c[a] - b.r - 0.1);
      s.hi[a] = std::max(s.hi[a], c[a] + b.r + 0.1);
    }
  }
  s.field = [balls = std::move(balls), k](double x, double y, double z) {
    double d[8];
    double dmin = 1e300;
    const std::size_t n = balls.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = x - balls[i].x, dy = y - balls[i].y, dz = z - balls[i].z;
      d[i] = std::sqrt(dx * dx + dy * dy + dz * dz) - balls[i].r;
      dmin = std::min(dmin, d[i]);
    }
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) sum += std::exp((dmin - d[i]) / k);
    return dmin - k * std::log(sum);
  };
  s.lipschitz = 1.0;
  return s;
}

// max(gyroid / omega, |p| - 1): the gyroid term has |grad| <= sqrt(6).
ImplicitShape gyroid_ball(Rng& rng) {
  const double omega = 2 * kPi / 0.8;  // 2.5 periods across the ball
  const double px = rng.uniform(0, 2 * kPi), py = rng.uniform(0, 2 * kPi), pz = rng.uniform(0, 2 * kPi);
  ImplicitShape s;
  s.field = [omega, px, py, pz](double x, double y, double z) {
    const double u = omega * x + px, v = omega * y + py, w = omega * z + pz;
    const double g = (std::sin(u) * std::cos(v) + std::sin(v) * std::cos(w) + std::sin(w) * std::cos(u)) / omega;
    return std::max(g, std::sqrt(x * x + y * y + z * z) - 1.0);
  };
  s.lipschitz = std::sqrt(6.0);
  s.lo = {-1.1, -1.1, -1.1};
  s.hi = {1.1, 1.1, 1.1};
  return s;
}

}  // namespace

const char* shape_name(Shape kind) {
  switch (kind) {
    case Shape::Sphere: return "sphere";
    case Shape::Torus: return "torus";
    case Shape::Blobs: return "blobs";
    case Shape::GyroidBall: return "gyroid_ball";
  }
  return "?";
}

std::optional<Shape> shape_from_name(std::string_view name) {
  for (Shape s : {Shape::Sphere, Shape::Torus, Shape::Blobs, Shape::GyroidBall}) {
    if (name == shape_name(s)) return s;
  }
  return std::nullopt;
}

ImplicitShape make_shape(Shape kind, uint64_t seed) {
  Rng rng(seed ^ (0x5A17ull * (static_cast<uint64_t>(kind) + 1)));
  switch (kind) {
    case Shape::Sphere: return sphere(rng);
    case Shape::Torus: return torus(rng);
    case Shape::Blobs: return blobs(rng);
    case Shape::GyroidBall: return gyroid_ball(rng);
  }
  throw std::invalid_argument("make_shape: unknown shape");
}

namespace {

FlatMesh extract(const ImplicitShape& s, int resolution, std::size_t reserve) {
  if (resolution < 2) throw std::invalid_argument("isosurface: resolution must be >= 2");
  MarchingCubesOptions opt;
  opt.lipschitz = s.lipschitz;
  opt.close_at_box = true;
  opt.reserve_triangles = reserve;
  return marching_cubes(s.field, Grid::cubic(s.lo, s.hi, resolution), opt);
}

int scaled_resolution(int probe_resolution, std::size_t probe_triangles, std::size_t target) {
  const double ratio = static_cast<double>(target) / static_cast<double>(std::max<std::size_t>(probe_triangles, 1));
  const double r = probe_resolution * std::sqrt(ratio);
  return static_cast<int>(std::clamp(std::lround(r), 2l, 1l << 20));
}

}  // namespace

FlatMesh isosurface(Shape kind, int resolution, uint64_t seed) {
  return extract(make_shape(kind, seed), resolution, 0);
}

int resolution_for_triangle_count(Shape kind, std::size_t target_triangles, uint64_t seed) {
  const ImplicitShape s = make_shape(kind, seed);
  int res = 40;
  res = scaled_resolution(res, extract(s, res, 0).num_faces(), target_triangles);
  // A second, finer probe when the first was far off: small grids miss detail.
  if (res > 80) {
    const int probe = std::min(res, 160);
    res = scaled_resolution(probe, extract(s, probe, 0).num_faces(), target_triangles);
  }
  return res;
}

FlatMesh shape_by_triangle_count(Shape kind, std::size_t target_triangles, uint64_t seed) {
  const ImplicitShape s = make_shape(kind, seed);
  const int res = resolution_for_triangle_count(kind, target_triangles, seed);
  FlatMesh mesh = extract(s, res, target_triangles + target_triangles / 8);
  const double ratio = static_cast<double>(mesh.num_faces()) / static_cast<double>(std::max<std::size_t>(target_triangles, 1));
  if (ratio < 0.9 || ratio > 1.1) {
    const int again = scaled_resolution(res, mesh.num_faces(), target_triangles);
    if (again != res) mesh = extract(s, again, target_triangles + target_triangles / 8);
  }
  return mesh;
}

}  // namespace ninety::generate
