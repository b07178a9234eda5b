#include "dem/branching.hpp"

#include "dem/random.hpp"

namespace dem {
namespace {

// A particle the branching touches: active and not fixed (an `active` shorter than the
// particles leaves the rest active).
bool mobile(const Particles& p, const std::vector<std::uint8_t>& active, std::size_t i) {
  return !p.fixed[i] && (i >= active.size() || active[i]);
}

}  // namespace

void perturbVelocities(Particles& p, const std::vector<std::uint8_t>& active, std::uint64_t seed, double noise) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!mobile(p, active, i)) continue;
    CounterRng rng(seed, Stream::Branch, static_cast<std::uint64_t>(p.id[i]));
    p.vx[i] += noise * rng.normal();
    p.vy[i] += noise * rng.normal();
    p.vz[i] += noise * rng.normal();
  }
}

void scaleVelocities(Particles& p, const std::vector<std::uint8_t>& active, double factor) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!mobile(p, active, i)) continue;
    for (auto* v : {&p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz}) (*v)[i] *= factor;
  }
}

}  // namespace dem
