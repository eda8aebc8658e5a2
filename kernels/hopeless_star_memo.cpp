// The per-thread table of HopelessStarMemo (see hopeless_star_memo.h).
#include "kernels/hopeless_star_memo.h"

#include <array>
#include <cstring>

#include "mesh/random_stream.h"

namespace ninety {

namespace {

struct Fingerprint {
  uint64_t a = 0, b = 0;
  bool operator==(const Fingerprint& o) const { return a == o.a && b == o.b; }
};

Fingerprint fingerprint(int32_t v, const std::vector<Vec3>& star, double fold_cos) {
  Fingerprint f{mix64(0x6a09e667f3bcc908ULL ^ static_cast<uint64_t>(star.size())),
                mix64(0xbb67ae8584caa73bULL + static_cast<uint64_t>(v))};
  auto add = [&](double c) {
    uint64_t bits;
    std::memcpy(&bits, &c, sizeof bits);
    f.a = mix64(f.a ^ bits);
    f.b = mix64(f.b + bits * 0x9e3779b97f4a7c15ULL);
  };
  add(fold_cos);
  for (const Vec3& p : star)
    for (double c : {p.x, p.y, p.z}) add(c);
  return f;
}

// Direct-mapped: a newer star replaces an older one in its slot. 2^16
// slots of 24 bytes (1.5 MB a thread) hold a round's distinct hopeless
// stars of a million-triangle mesh several times over.
constexpr std::size_t kSlots = std::size_t{1} << 16;

struct Slot {
  Fingerprint key;
  int32_t vertex = -1;
};

std::vector<Slot>& table() {
  thread_local std::vector<Slot> slots(kSlots);
  return slots;
}

}  // namespace

bool HopelessStarMemo::known(int32_t v, const std::vector<Vec3>& star, double fold_cos) {
  const Fingerprint f = fingerprint(v, star, fold_cos);
  const Slot& s = table()[f.a & (kSlots - 1)];
  return s.vertex == v && s.key == f;
}

void HopelessStarMemo::remember(int32_t v, const std::vector<Vec3>& star, double fold_cos) {
  const Fingerprint f = fingerprint(v, star, fold_cos);
  Slot& s = table()[f.a & (kSlots - 1)];
  s.key = f;
  s.vertex = v;
}

}  // namespace ninety
