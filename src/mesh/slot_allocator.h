// SlotAllocator: where a topology edit takes its new triangle and vertex
// slots from, and where it puts the ones it frees. Serial edits use the
// mesh's free lists. In a parallel pass each patch gets its own allocator
// holding slots reserved for it before the pass's round starts, so which
// slot an edit gets never depends on thread timing, and the live counts are
// settled after the round from the allocators' net changes.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "mesh/corner_mesh.h"

namespace ninety {

class SlotAllocator {
 public:
  // Serial: the mesh's own free lists.
  explicit SlotAllocator(CornerMesh& mesh) : mesh_(mesh), local_(false) {}
  // Local: exactly these (dead) slots, plus whatever this patch frees.
  SlotAllocator(CornerMesh& mesh, std::vector<int32_t> faces, std::vector<int32_t> vertices)
      : mesh_(mesh), local_(true), faces_(std::move(faces)), vertices_(std::move(vertices)) {}

  int32_t take_face() {
    edited_ = true;
    if (!local_) return mesh_.allocate_face();
    return pop(faces_, face_change_);
  }
  int32_t take_vertex() {
    edited_ = true;
    if (!local_) return mesh_.allocate_vertex();
    return pop(vertices_, vertex_change_);
  }
  void release_face(int32_t t) {
    edited_ = true;
    if (!local_) return mesh_.free_face(t);
    mesh_.clear_face(t);
    faces_.push_back(t);
    --face_change_;
  }
  void release_vertex(int32_t v) {
    edited_ = true;
    if (!local_) return mesh_.free_vertex(v);
    mesh_.clear_vertex(v);
    vertices_.push_back(v);
    --vertex_change_;
  }

  // Local mode: the slots left over, and the net change in live elements.
  const std::vector<int32_t>& spare_faces() const { return faces_; }
  const std::vector<int32_t>& spare_vertices() const { return vertices_; }
  int32_t face_change() const { return face_change_; }
  // True once any slot was taken or released, or an edit that needs no
  // slot (an edge flip) said so: the topology changed.
  bool edited() const { return edited_; }
  void mark_edited() { edited_ = true; }
  int32_t vertex_change() const { return vertex_change_; }

 private:
  static int32_t pop(std::vector<int32_t>& stack, int32_t& change) {
    if (stack.empty()) throw std::logic_error("SlotAllocator: a patch used more slots than were reserved for it");
    const int32_t s = stack.back();
    stack.pop_back();
    ++change;
    return s;
  }

  CornerMesh& mesh_;
  bool local_;
  std::vector<int32_t> faces_, vertices_;
  int32_t face_change_ = 0, vertex_change_ = 0;
  bool edited_ = false;
};

}  // namespace ninety
