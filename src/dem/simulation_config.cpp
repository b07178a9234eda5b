#include "dem/simulation_config.hpp"

#include <cmath>
#include <sstream>

namespace dem {
namespace {

void require(bool ok, const std::string& key, double value, const std::string& range) {
  if (ok) return;
  std::ostringstream s;
  s << key << " = " << value << " is out of range: allowed " << range;
  throw ConfigError(s.str());
}

}  // namespace

double smallestPairMass(const SimulationConfig& c) {
  const double d = c.particles.diameter_min;
  const double m = c.particles.density * M_PI * d * d * d / 6.0;
  return 0.5 * m;
}

void validate(const SimulationConfig& c) {
  const auto& p = c.particles;
  require(p.count >= 1, "particles.count", p.count, ">= 1");
  require(p.diameter_min > 0.0, "particles.diameter_min", p.diameter_min, "> 0");
  require(p.diameter_max >= p.diameter_min && p.diameter_max <= 2.0 * p.diameter_min, "particles.diameter_max",
          p.diameter_max, "[diameter_min, 2 diameter_min]");
  require(p.density > 0.0, "particles.density", p.density, "> 0");

  const auto& k = c.contact;
  require(k.stiffness > 0.0, "contact.stiffness", k.stiffness, "> 0");
  require(k.restitution > 0.0 && k.restitution <= 1.0, "contact.restitution", k.restitution, "(0, 1]");
  require(k.friction >= 0.0 && k.friction <= 10.0, "contact.friction", k.friction, "[0, 10]");
  require(k.tangential_damping_ratio >= 0.0, "contact.tangential_damping_ratio", k.tangential_damping_ratio,
          ">= 0");

  const auto& r = c.run;
  require(r.gravity > 0.0, "run.gravity", r.gravity, "> 0");
  // A collision must span at least 10 steps for velocity Verlet to resolve it.
  const double t_c = contactDuration(k, smallestPairMass(c));
  std::ostringstream dt_range;
  dt_range << "(0, " << t_c / 10.0 << "] (a tenth of the shortest contact time " << t_c << ")";
  require(r.dt > 0.0 && r.dt <= t_c / 10.0, "run.dt", r.dt, dt_range.str());
  require(r.steps >= 1, "run.steps", static_cast<double>(r.steps), ">= 1");
  require(r.skin > 0.0 && r.skin <= 1.0, "run.skin", r.skin, "(0, 1]");
  require(r.fill_spacing >= p.diameter_max && r.fill_spacing <= 3.0, "run.fill_spacing", r.fill_spacing,
          "[particles.diameter_max, 3]");
  require(r.sample_start_time >= 0.0 && r.sample_start_time < r.steps * r.dt, "run.sample_start_time",
          r.sample_start_time, "[0, steps*dt)");
  require(r.sample_interval_steps >= 1, "run.sample_interval_steps", r.sample_interval_steps, ">= 1");
  require(r.timeseries_interval_steps >= 1, "run.timeseries_interval_steps", r.timeseries_interval_steps, ">= 1");
  require(r.frame_interval_steps >= 0, "run.frame_interval_steps", r.frame_interval_steps, ">= 0 (0: none)");
  require(r.branch_velocity_noise >= 0.0 && r.branch_velocity_noise <= 1.0, "run.branch_velocity_noise",
          r.branch_velocity_noise, "[0, 1]");

  const auto& s = c.steady;
  require(s.window >= 20.0 * r.timeseries_interval_steps * r.dt, "steady.window", s.window,
          ">= 20 records of run.timeseries_interval_steps");
  require(s.max_drift_rate > 0.0 && s.max_drift_rate <= 1.0, "steady.max_drift_rate", s.max_drift_rate, "(0, 1]");
  require(s.significance >= 0.0 && s.significance <= 10.0, "steady.significance", s.significance, "[0, 10]");
  require(s.check_interval > 0.0 && s.check_interval <= s.window, "steady.check_interval", s.check_interval,
          "(0, steady.window]");
  require(s.max_remaining >= 0.0 && s.max_remaining <= 1.0, "steady.max_remaining", s.max_remaining,
          "[0, 1] (0: the remaining approach is not judged)");
  require(s.remaining_significance >= 0.0 && s.remaining_significance <= 10.0, "steady.remaining_significance",
          s.remaining_significance, "[0, 10]");
  require(s.approach_windows >= 1.0 && s.approach_windows <= 20.0, "steady.approach_windows", s.approach_windows,
          "[1, 20]");
  require(s.extrapolate_at == 0.0 || (s.extrapolate_at >= 2.0 && s.extrapolate_at <= 100.0), "steady.extrapolate_at",
          s.extrapolate_at, "0 (never) or [2, 100] windows");

  const auto& g = c.coarse_grain;
  require(g.width > 0.0 && g.width <= 5.0, "coarse_grain.width", g.width, "(0, 5]");
  require(g.spacing > 0.0 && g.spacing <= g.width, "coarse_grain.spacing", g.spacing, "(0, coarse_grain.width]");
  require(g.y_max > g.width, "coarse_grain.y_max", g.y_max, "> coarse_grain.width");
  require(g.profile_bin > 0.0 && g.profile_bin <= 1.0, "coarse_grain.profile_bin", g.profile_bin, "(0, 1]");

  double area = 0.0;
  if (c.system == SystemKind::Bin) {
    const auto& b = c.bin;
    require(b.width >= 5.0 && b.width <= 1000.0, "bin.width", b.width, "[5, 1000]");
    require(b.thickness >= 5.0 && b.thickness <= 1000.0, "bin.thickness", b.thickness, "[5, 1000]");
    require(b.outlet_width >= 0.0 && b.outlet_width < b.width, "bin.outlet_width", b.outlet_width,
            "[0, bin.width) (0 closes the outlet)");
    require(b.reinsert_min_height > 0.0, "bin.reinsert_min_height", b.reinsert_min_height, "> 0");
    require(b.reinsert_max_height > b.reinsert_min_height, "bin.reinsert_max_height", b.reinsert_max_height,
            "> bin.reinsert_min_height");
    require(b.exit_depth >= p.diameter_max, "bin.exit_depth", b.exit_depth,
            ">= particles.diameter_max (clear of the outlet edges)");
    require(std::fmod(b.width, g.spacing) < 1e-9 || g.spacing - std::fmod(b.width, g.spacing) < 1e-9,
            "coarse_grain.spacing", g.spacing, "a divisor of bin.width");
    area = b.width * b.thickness;
  } else {
    const auto& in = c.incline;
    require(in.angle_deg >= 0.0 && in.angle_deg <= 45.0, "incline.angle_deg", in.angle_deg, "[0, 45]");
    require(in.length >= 5.0 && in.length <= 1000.0, "incline.length", in.length, "[5, 1000]");
    require(in.width >= 5.0 && in.width <= 1000.0, "incline.width", in.width, "[5, 1000]");
    require(in.base_thickness > 0.0 && in.base_thickness <= 5.0, "incline.base_thickness", in.base_thickness,
            "(0, 5]");
    area = in.length * in.width;
  }
  // The loose initial lattice must hold all particles within a sane height.
  const double per_layer = std::floor((c.system == SystemKind::Bin ? c.bin.width : c.incline.length) /
                                      r.fill_spacing) *
                           std::floor((c.system == SystemKind::Bin ? c.bin.thickness : c.incline.width) /
                                      r.fill_spacing);
  const double max_particles = per_layer * std::floor(400.0 / r.fill_spacing);
  std::ostringstream count_range;
  count_range << "[1, " << max_particles << "] (what fits a loose fill of the " << area << " d^2 base)";
  require(p.count <= max_particles, "particles.count", p.count, count_range.str());
}

}  // namespace dem
