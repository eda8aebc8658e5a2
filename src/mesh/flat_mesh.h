// FlatMesh: a triangle mesh as flat arrays, the exchange format between the
// readers/writers, the generators, the statistics and the engine.
//
// Positions are structure-of-arrays (x[i], y[i], z[i]); faces are three vertex
// indices per triangle, counter-clockwise seen from outside, 0-based.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ninety {

struct FlatMesh {
  std::vector<double> x, y, z;
  std::vector<int32_t> faces;  // 3 * num_faces()

  std::size_t num_vertices() const { return x.size(); }
  std::size_t num_faces() const { return faces.size() / 3; }

  void add_vertex(double px, double py, double pz) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
  }
  void add_face(int32_t a, int32_t b, int32_t c) {
    faces.push_back(a);
    faces.push_back(b);
    faces.push_back(c);
  }
};

}  // namespace ninety
