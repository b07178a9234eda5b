#include "plot/field_comparison.hpp"

#include <algorithm>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace plot {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

ResampledVelocity resampleVelocity(const GriddedVelocity& field, const std::vector<double>& xs,
                                   const std::vector<double>& ys) {
  ResampledVelocity out;
  out.v_x.reserve(xs.size() * ys.size());
  for (const double y : ys)
    for (const double x : xs) {
      const std::optional<Point2> v = interpolateVelocity(field, {x, y});
      out.v_x.push_back(v ? (*v)[0] : kNaN);
      out.v_y.push_back(v ? (*v)[1] : kNaN);
      out.speed.push_back(v ? std::hypot((*v)[0], (*v)[1]) : kNaN);
    }
  return out;
}

RelativeDifference relativeDifference(const std::vector<double>& model, const std::vector<double>& reference,
                                      const std::vector<std::int64_t>& mask) {
  if (model.size() != reference.size() || (!mask.empty() && mask.size() != model.size()))
    throw std::invalid_argument("relativeDifference: model (" + std::to_string(model.size()) + "), reference (" +
                                std::to_string(reference.size()) + ") and mask (" + std::to_string(mask.size()) +
                                ") disagree in size");
  RelativeDifference d;
  std::vector<double> r;
  for (std::size_t k = 0; k < model.size(); ++k) {
    if (!mask.empty() && mask[k] == 0) continue;
    if (!std::isfinite(model[k]) || !std::isfinite(reference[k]) || reference[k] == 0.0) continue;
    r.push_back(std::fabs(model[k] - reference[k]) / std::fabs(reference[k]));
  }
  d.count = r.size();
  if (r.empty()) return {kNaN, kNaN, kNaN, 0};
  double sum = 0.0;
  for (double x : r) sum += x;
  d.mean = sum / static_cast<double>(r.size());
  std::sort(r.begin(), r.end());
  d.max = r.back();
  const std::size_t h = r.size() / 2;
  d.median = r.size() % 2 ? r[h] : 0.5 * (r[h - 1] + r[h]);
  return d;
}

RowProfile rowAverage(const std::vector<double>& values, const std::vector<double>& se, std::size_t nx,
                      std::size_t ny) {
  if (values.size() != nx * ny || (!se.empty() && se.size() != values.size()))
    throw std::invalid_argument("rowAverage: " + std::to_string(values.size()) + " values (" +
                                std::to_string(se.size()) + " se) for a " + std::to_string(ny) + " x " +
                                std::to_string(nx) + " map");
  RowProfile p;
  for (std::size_t j = 0; j < ny; ++j) {
    double sum = 0.0, var = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < nx; ++i) {
      const std::size_t k = j * nx + i;
      if (!std::isfinite(values[k]) || (!se.empty() && !std::isfinite(se[k]))) continue;
      sum += values[k];
      if (!se.empty()) var += se[k] * se[k];
      ++n;
    }
    const double count = static_cast<double>(n);
    p.mean.push_back(n ? sum / count : kNaN);
    if (!se.empty()) p.se.push_back(n ? std::sqrt(var) / count : kNaN);
    p.count.push_back(n);
  }
  return p;
}

RelativeDifference profileDifference(const std::vector<double>& y_model, const std::vector<double>& v_model,
                                     const std::vector<double>& y_reference, const std::vector<double>& v_reference,
                                     double y_low, double y_high) {
  std::vector<double> model, reference;
  for (std::size_t j = 0; j < y_reference.size(); ++j) {
    const double y = y_reference[j];
    if (!(y >= y_low && y <= y_high) || y_model.size() < 2) continue;
    const auto above = std::upper_bound(y_model.begin(), y_model.end(), y);
    if (above == y_model.begin() || above == y_model.end()) continue;
    const std::size_t k = static_cast<std::size_t>(above - y_model.begin());
    const double w = (y - y_model[k - 1]) / (y_model[k] - y_model[k - 1]);
    model.push_back((1.0 - w) * v_model[k - 1] + w * v_model[k]);
    reference.push_back(v_reference[j]);
  }
  return relativeDifference(model, reference, {});
}

}  // namespace plot
