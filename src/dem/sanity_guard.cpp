#include "dem/sanity_guard.hpp"

#include <cmath>
#include <sstream>

namespace dem {
namespace {

[[noreturn]] void fail(const Simulation& sim, std::size_t i, const std::string& what) {
  std::ostringstream s;
  s << "blow-up guard at step " << sim.stepCount() << " (t = " << sim.time() << "), particle id "
    << sim.particles().id[i] << ": " << what;
  throw BlowUpError(s.str());
}

}  // namespace

void checkSanity(const Simulation& sim, const GuardLimits& limits, double mean_diameter) {
  const Particles& p = sim.particles();
  const std::vector<std::uint8_t>& active = sim.active();
  const double base = sim.spec().base ? sim.spec().base->height : 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!active[i] || p.fixed[i]) continue;
    const double v[6] = {p.x[i], p.y[i], p.z[i], p.vx[i], p.vy[i], p.vz[i]};
    for (double value : v)
      if (!std::isfinite(value)) fail(sim, i, "non-finite position or velocity");
    if (p.y[i] < base - limits.max_depth || p.y[i] > base + limits.max_height) {
      std::ostringstream s;
      s << "height y = " << p.y[i] << " outside [" << base - limits.max_depth << ", " << base + limits.max_height
        << "]";
      fail(sim, i, s.str());
    }
    const double speed = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]);
    if (speed > limits.max_speed) fail(sim, i, "speed " + std::to_string(speed) + " > " +
                                                   std::to_string(limits.max_speed));
  }
  // Overlaps, over the touching pairs of a fresh list (no skin).
  NeighbourList list;
  list.build(p, active, sim.spec().domain, 1e-9);
  const double limit = limits.max_overlap_fraction * mean_diameter;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!active[i] || p.fixed[i]) continue;
    for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
      const std::size_t j = static_cast<std::size_t>(list.neighbours()[k]);
      const double overlap = p.radius[i] + p.radius[j] - norm(sim.spec().domain.separation(p.position(i), p.position(j)));
      if (overlap > limit) {
        std::ostringstream s;
        s << "overlap " << overlap << " with particle id " << p.id[j] << " exceeds " << limit << " ("
          << limits.max_overlap_fraction << " d)";
        fail(sim, i, s.str());
      }
    }
    if (sim.spec().base) {
      const Vec3 q = sim.spec().base->nearestSolidPoint(p.position(i));
      const double overlap = p.radius[i] - norm(q - p.position(i));
      if (overlap > limit) fail(sim, i, "overlap " + std::to_string(overlap) + " with the base exceeds " +
                                            std::to_string(limit));
    }
  }
}

}  // namespace dem
