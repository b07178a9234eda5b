#include "plot/flow_type_field.hpp"

#include <stdexcept>

namespace plot {

Point2 flowTypeVelocity(double psi, const Point2& r, double shear_rate) {
  return {shear_rate * r[1], psi * shear_rate * r[0]};
}

std::vector<Streamline> flowTypeStreamlines(double psi, const FlowTypeView& view) {
  if (!(psi >= -1.0 && psi <= 1.0))
    throw std::invalid_argument("flow type psi = " + std::to_string(psi) + ": must be in [-1, 1]");
  if (!(view.half_width > 0.0) || !(view.step > 0.0) || view.seeds_per_axis < 2)
    throw std::invalid_argument("flow-type view: half_width = " + std::to_string(view.half_width) +
                                " and step = " + std::to_string(view.step) +
                                " must be > 0, seeds_per_axis = " + std::to_string(view.seeds_per_axis) +
                                " must be >= 2");
  const double h = view.half_width;
  const TraceDomain domain{-h, h, -h, h, false};
  // Seeds off the origin (a stagnation point); both axes, so that every family of
  // curves (hyperbolas opening in y and in x) is hit.
  const double inner = h / static_cast<double>(view.seeds_per_axis);
  std::vector<Point2> seeds = seedsOnLine({0.0, inner}, {0.0, h * 0.999}, view.seeds_per_axis);
  if (psi >= 0.0) {  // for psi < 0 the closed curves through -y repeat those through +y
    const std::vector<Point2> lower = seedsOnLine({0.0, -inner}, {0.0, -h * 0.999}, view.seeds_per_axis);
    seeds.insert(seeds.end(), lower.begin(), lower.end());
  }
  if (psi > 0.0) {  // hyperbolas opening in x are reached from the x-axis only
    for (const Point2& s : seedsOnLine({inner, 0.0}, {h * 0.999, 0.0}, view.seeds_per_axis)) {
      seeds.push_back(s);
      seeds.push_back({-s[0], 0.0});
    }
  }
  StreamlineSettings settings;
  settings.step = view.step;
  settings.max_length = 16.0 * h;
  settings.min_speed = 1e-9;
  const VelocitySampler v = [psi](const Point2& r) -> std::optional<Point2> { return flowTypeVelocity(psi, r); };
  return traceStreamlines(v, domain, seeds, settings);
}

}  // namespace plot
