// PassChecker: verifies the whole quality contract on the working mesh after
// a pass (`remesh --check`): the corner table is an oriented manifold, no
// triangle is degenerate or has an angle below the floor, the obtuse count
// did not rise, and every vertex lies on the input surface. Returns a
// message naming the first offending element, or "" when all holds.
#pragma once
#include <cstdint>
#include <string>

#include "engine/remesher.h"

namespace ninety {

class PassChecker {
 public:
  explicit PassChecker(const Remesher& remesher);
  std::string check(const Remesher& remesher);

 private:
  int64_t last_obtuse_;
};

}  // namespace ninety
