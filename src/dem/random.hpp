// Reproducible randomness (STYLE.md): every draw is a pure function of
// (seed, stream, key, draw index), so results do not depend on thread count or
// call order. The stream ids of the whole project are listed here, once.
#pragma once
#include <cmath>
#include <cstdint>

namespace dem {

enum class Stream : std::uint64_t {
  InitialFill = 1,    // key: lattice site permutation and jitter
  Diameters = 2,      // key: particle index
  InitialVelocity = 3,
  Reinsertion = 4,    // key: reinsertion event number
  BumpyBase = 5,      // key: base generation
  Branch = 6,         // key: particle id (a member's perturbation of a steady state)
};

// splitmix64 finaliser: a strong 64-bit mixing function.
inline std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class CounterRng {
 public:
  CounterRng(std::uint64_t seed, Stream stream, std::uint64_t key)
      : base_(mix64(mix64(mix64(seed) ^ static_cast<std::uint64_t>(stream)) ^ key)) {}
  std::uint64_t next() { return mix64(base_ ^ mix64(count_++)); }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double normal() {  // Box-Muller
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  std::uint64_t below(std::uint64_t n) { return next() % n; }

 private:
  std::uint64_t base_;
  std::uint64_t count_ = 0;
};

}  // namespace dem
