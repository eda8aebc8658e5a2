// Shared helpers for the tests: small hand-made meshes, where the data sets
// are, mesh snapshots for "left exactly as it was" checks, temp directories.
#pragma once
#include <cmath>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "mesh/corner_mesh.h"
#include "mesh/flat_mesh.h"

namespace ninety::test {

// A planar patch of equilateral triangles: rows x cols lattice points,
// spacing 1, in the plane z = 0, counter-clockwise seen from +z.
inline FlatMesh triangle_lattice(int rows, int cols) {
  FlatMesh m;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) m.add_vertex(c + 0.5 * (r % 2), r * std::sqrt(3.0) / 2, 0);
  auto id = [&](int r, int c) { return r * cols + c; };
  for (int r = 0; r + 1 < rows; ++r)
    for (int c = 0; c + 1 < cols; ++c) {
      if (r % 2 == 0) {
        m.add_face(id(r, c), id(r, c + 1), id(r + 1, c));
        m.add_face(id(r, c + 1), id(r + 1, c + 1), id(r + 1, c));
      } else {
        m.add_face(id(r, c), id(r + 1, c + 1), id(r + 1, c));
        m.add_face(id(r, c), id(r, c + 1), id(r + 1, c + 1));
      }
    }
  return m;
}

// The unit cube, outward counter-clockwise faces; vertex = x + 2y + 4z.
inline FlatMesh unit_cube() {
  FlatMesh m;
  for (int v = 0; v < 8; ++v) m.add_vertex(v & 1, (v >> 1) & 1, (v >> 2) & 1);
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.add_face(q[0], q[1], q[2]);
    m.add_face(q[0], q[2], q[3]);
  }
  return m;
}

// A flat rhombus (0,0) (1,-0.6) (2,0) (1,0.6) of two triangles, cut along
// its long diagonal (opposite angles 118 degrees each) or its short one.
inline FlatMesh rhombus(bool long_diagonal) {
  FlatMesh m;
  m.add_vertex(0, 0, 0);
  m.add_vertex(1, -0.6, 0);
  m.add_vertex(2, 0, 0);
  m.add_vertex(1, 0.6, 0);
  if (long_diagonal) {
    m.add_face(0, 1, 2);
    m.add_face(0, 2, 3);
  } else {
    m.add_face(0, 1, 3);
    m.add_face(1, 2, 3);
  }
  return m;
}

// The project's bundled meshes (always there) and the shared data set (only
// beside a developer's checkout; tests that need it skip without it).
inline std::string bundled(const std::string& name) { return std::string(NINETY_SOURCE_DIR) + "/data/" + name; }
inline std::string dataset(const std::string& name) {
  return std::string(NINETY_SOURCE_DIR) + "/../shared/data/meshimp/" + name;
}
inline bool exists(const std::string& path) { return std::filesystem::exists(path); }

struct Snapshot {
  std::vector<double> x, y, z;
  std::vector<int32_t> V, O, vc;
  explicit Snapshot(const CornerMesh& m) : x(m.x), y(m.y), z(m.z), V(m.V), O(m.O), vc(m.vertex_corner) {}
  bool same_as(const CornerMesh& m) const {
    return x == m.x && y == m.y && z == m.z && V == m.V && O == m.O && vc == m.vertex_corner;
  }
};

inline std::filesystem::path fresh_temp_dir(const std::string& tag) {
  auto dir = std::filesystem::temp_directory_path() /
             ("ninety-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(std::rand()));
  std::filesystem::create_directories(dir);
  return dir;
}

// A fresh directory under the system temp dir, removed at scope exit.
struct TempDir {
  std::filesystem::path path = fresh_temp_dir("io");
  TempDir() = default;
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

}  // namespace ninety::test
