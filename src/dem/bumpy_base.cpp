#include "dem/bumpy_base.hpp"

#include <cmath>

#include "dem/initial_fill.hpp"
#include "dem/simulation.hpp"

namespace dem {

std::vector<Vec3> generateBumpyBase(const BumpyBaseParameters& params) {
  SystemSpec spec;
  spec.domain = Domain{0.0, params.length, 0.0, params.width};
  spec.gravity = {0.0, -1.0, 0.0};
  // Only the geometry matters here: a softer contact allows a larger step.
  spec.contact.stiffness = 1e5;
  spec.contact.restitution = 0.1;
  spec.contact.friction = 0.0;
  spec.base = FlatBase{0.0, 0.0, 0.0};
  const double m_eff = 0.5 * M_PI * std::pow(params.diameter, 3) / 6.0;
  spec.dt = contactDuration(spec.contact, m_eff) / 20.0;
  spec.skin = 0.2;

  const double solid_volume = 0.64 * params.pack_height * params.length * params.width;
  ParticleConfig pc;
  pc.count = static_cast<int>(solid_volume / (M_PI * std::pow(params.diameter, 3) / 6.0));
  pc.diameter_min = pc.diameter_max = params.diameter;
  Particles p;
  addRandomFill(p, FillRegion{spec.domain, 0.0}, pc, 1.15 * params.diameter, params.seed ^ 0xba5eULL);

  Simulation sim(spec, std::move(p));
  // Settle: fall, then relax until the kinetic energy per particle is negligible.
  const long chunk = static_cast<long>(1.0 / spec.dt);
  for (int k = 0; k < params.max_settle_time; ++k) {
    sim.advance(chunk);
    if (k >= 6 && sim.kineticEnergy() / pc.count < params.settled_energy) break;
  }
  std::vector<Vec3> slice;
  const Particles& q = sim.particles();
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double y = q.y[i] - params.slice_bottom;
    // wrapped: the centres have drifted since the last rebuild wrapped them
    if (y >= 0.0 && y <= params.thickness) slice.push_back({spec.domain.wrapX(q.x[i]), y, spec.domain.wrapZ(q.z[i])});
  }
  return slice;
}

}  // namespace dem
