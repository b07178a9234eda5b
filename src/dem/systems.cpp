#include "dem/systems.hpp"

#include <algorithm>
#include <cmath>

#include "dem/bumpy_base.hpp"
#include "dem/initial_fill.hpp"

namespace dem {

Vec3 gravityVector(const SimulationConfig& c) {
  if (c.system == SystemKind::Bin) return {0.0, -c.run.gravity, 0.0};
  const double theta = c.incline.angle_deg * M_PI / 180.0;
  return {c.run.gravity * std::sin(theta), -c.run.gravity * std::cos(theta), 0.0};
}

BuiltSystem buildSystem(const SimulationConfig& c, std::uint64_t seed, const Particles* state) {
  BuiltSystem out;
  SystemSpec& s = out.spec;
  s.gravity = gravityVector(c);
  s.contact = c.contact;
  const double d_mean = 0.5 * (c.particles.diameter_min + c.particles.diameter_max);
  s.contact.mean_pair_mass = 0.5 * c.particles.density * M_PI * std::pow(d_mean, 3) / 6.0;
  s.dt = c.run.dt;
  s.skin = c.run.skin;
  s.seed = seed;
  double fill_bottom = 0.0;
  if (c.system == SystemKind::Bin) {
    s.domain = Domain{-0.5 * c.bin.width, c.bin.width, 0.0, c.bin.thickness};
    s.base = FlatBase{0.0, 0.0, c.bin.outlet_width};
    s.outlet = ReinsertionParameters{c.bin.exit_depth, c.bin.reinsert_min_height, c.bin.reinsert_max_height};
    out.base_height = 0.0;
  } else {
    s.domain = Domain{0.0, c.incline.length, 0.0, c.incline.width};
    BumpyBaseParameters bp;
    bp.length = c.incline.length;
    bp.width = c.incline.width;
    bp.thickness = c.incline.base_thickness;
    bp.seed = c.incline.base_seed;
    double top = 0.0;
    if (state) {
      for (std::size_t i = 0; i < state->size(); ++i)
        if (state->fixed[i]) top = std::max(top, state->y[i] + state->radius[i]);
    } else {
      for (const Vec3& r : generateBumpyBase(bp)) {
        out.particles.add(r, bp.diameter, c.particles.density, /*is_fixed=*/true);
        top = std::max(top, r.y + 0.5 * bp.diameter);
      }
    }
    // A plain floor under the slice catches anything that slips between base spheres.
    s.base = FlatBase{-0.5 * bp.diameter, 0.0, 0.0};
    out.base_height = top;
    fill_bottom = top + 0.1;
  }
  s.free_surface.y_start = out.base_height + 2.0;
  if (!state) addRandomFill(out.particles, FillRegion{s.domain, fill_bottom}, c.particles, c.run.fill_spacing, seed);
  return out;
}

}  // namespace dem
