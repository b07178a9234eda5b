// Particle state as structure of arrays (contiguous per component) for the
// vectorisable loops. Spheres: m = rho pi d^3/6, I = (2/5) m R^2 (doc/DESIGN.md Sec. 2).
// Fixed particles (the bumpy base) have inv_mass = inv_inertia = 0 and are never moved.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "dem/vec3.hpp"

namespace dem {

struct Particles {
  std::vector<double> x, y, z;     // position
  std::vector<double> vx, vy, vz;  // velocity c
  std::vector<double> wx, wy, wz;  // angular velocity w
  std::vector<double> fx, fy, fz;  // force
  std::vector<double> tx, ty, tz;  // torque
  std::vector<double> radius, mass, inv_mass, inv_inertia;
  std::vector<std::uint8_t> fixed;       // 1: bumpy-base particle, held in place
  std::vector<std::uint8_t> reinserted;  // 1: has been re-inserted at least once
  std::vector<std::int64_t> id;          // stable identity across re-orderings

  std::size_t size() const { return x.size(); }
  Vec3 position(std::size_t i) const { return {x[i], y[i], z[i]}; }
  Vec3 velocity(std::size_t i) const { return {vx[i], vy[i], vz[i]}; }
  Vec3 angularVelocity(std::size_t i) const { return {wx[i], wy[i], wz[i]}; }

  // Appends a sphere of diameter d and density rho at rest.
  void add(Vec3 r, double diameter, double density, bool is_fixed = false) {
    const double R = 0.5 * diameter;
    const double m = density * M_PI * diameter * diameter * diameter / 6.0;
    x.push_back(r.x); y.push_back(r.y); z.push_back(r.z);
    for (auto* v : {&vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz}) v->push_back(0.0);
    radius.push_back(R);
    mass.push_back(m);
    inv_mass.push_back(is_fixed ? 0.0 : 1.0 / m);
    inv_inertia.push_back(is_fixed ? 0.0 : 1.0 / (0.4 * m * R * R));
    fixed.push_back(is_fixed ? 1 : 0);
    reinserted.push_back(0);
    id.push_back(static_cast<std::int64_t>(id.size()));
  }
  std::size_t countMobile() const {
    std::size_t n = 0;
    for (auto f : fixed) n += f ? 0 : 1;
    return n;
  }
};

}  // namespace dem
