#include "restitution_probe.hpp"

#include "dem/simulation.hpp"

namespace bench {
namespace {

dem::SystemSpec emptySpace(const dem::ContactParameters& contact, double dt) {
  dem::SystemSpec s;
  s.domain = dem::Domain{0.0, 20.0, 0.0, 20.0};
  s.gravity = {0.0, 0.0, 0.0};
  s.contact = contact;
  s.dt = dt;
  return s;
}

// A collision lasts ~1.6e-3; 0.03 is well past it.
constexpr double kRunTime = 0.03;

}  // namespace

double measuredPairRestitution(const dem::ContactParameters& contact, double d1, double d2, double dt) {
  dem::Particles p;
  p.add({8.0, 5.0, 10.0}, d1, 1.0);
  p.add({8.0 + 0.5 * (d1 + d2) + 0.01, 5.0, 10.0}, d2, 1.0);
  p.vx[0] = 0.5;
  p.vx[1] = -0.5;
  dem::Simulation sim(emptySpace(contact, dt), p);
  sim.advance(static_cast<long>(kRunTime / dt));
  const dem::Particles& q = sim.particles();
  const std::size_t a = q.id[0] == 0 ? 0 : 1, b = 1 - a;  // by identity: the engine may reorder
  return -(q.vx[a] - q.vx[b]) / 1.0;
}

double measuredWallRestitution(const dem::ContactParameters& contact, double d, double dt) {
  dem::SystemSpec s = emptySpace(contact, dt);
  s.base = dem::FlatBase{0.0, 0.0, 0.0};
  dem::Particles p;
  p.add({5.0, 0.5 * d + 0.01, 5.0}, d, 1.0);
  p.vy[0] = -1.0;
  dem::Simulation sim(s, p);
  sim.advance(static_cast<long>(kRunTime / dt));
  return sim.particles().vy[0] / 1.0;
}

}  // namespace bench
