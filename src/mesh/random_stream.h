// RandomStream: a counter-based random stream (SplitMix64 over a key), so
// that the numbers an operator sees depend only on (seed, pass, patch,
// attempt) and never on thread scheduling or on what other patches drew.
#pragma once
#include <cstdint>

namespace ninety {

inline uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class RandomStream {
 public:
  RandomStream(uint64_t seed, uint64_t a, uint64_t b = 0, uint64_t c = 0)
      : state_(mix64(mix64(mix64(seed ^ 0x9e3779b97f4a7c15ULL) + a) + b) + c) {}
  uint64_t next() {
    state_ += 0x9e3779b97f4a7c15ULL;
    return mix64(state_);
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  uint64_t state_;
};

}  // namespace ninety
