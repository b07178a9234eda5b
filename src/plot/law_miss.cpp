#include "plot/law_miss.hpp"

#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

#include "io/fit_points.hpp"

namespace plot {

std::vector<CaseMiss> lawMissByCase(const std::string& points_file, const std::string& residuals_file) {
  const auto points = io::numericRows(points_file, 4), residuals = io::numericRows(residuals_file, 3);
  if (points.size() != residuals.size())
    throw std::runtime_error(points_file + " has " + std::to_string(points.size()) + " points but " + residuals_file +
                             " " + std::to_string(residuals.size()) + " residuals");
  std::map<double, std::array<double, 3>> sums;  // case -> {sum w r, sum w, n}
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double x = points[k][0], y = points[k][1], se = points[k][2], control = points[k][3];
    if (residuals[k][0] != x || residuals[k][2] != control)
      throw std::runtime_error(points_file + " and " + residuals_file + " disagree at row " + std::to_string(k + 1));
    const double fitted = y - residuals[k][1] * se;
    if (!(se > 0.0) || !std::isfinite(fitted) || fitted == 0.0) continue;
    const double w = fitted * fitted / (se * se);  // 1/(relative se)^2: r is relative
    std::array<double, 3>& s = sums[control];
    s[0] += w * (y - fitted) / fitted;
    s[1] += w;
    s[2] += 1.0;
  }
  std::vector<CaseMiss> out;
  for (const auto& [control, s] : sums) out.push_back({control, static_cast<std::size_t>(s[2]), s[0] / s[1]});
  return out;
}

}  // namespace plot
