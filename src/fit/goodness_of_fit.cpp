#include "fit/goodness_of_fit.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace fit {

double runsStatistic(const std::vector<bool>& positive, std::size_t* runs_out) {
  const double n = static_cast<double>(positive.size());
  double np = 0.0;
  for (bool p : positive) np += p ? 1.0 : 0.0;
  const double nn = n - np;
  std::size_t runs = positive.empty() ? 0 : 1;
  for (std::size_t k = 1; k < positive.size(); ++k) runs += positive[k] != positive[k - 1] ? 1 : 0;
  if (runs_out) *runs_out = runs;
  if (np == 0.0 || nn == 0.0 || n < 3.0) return 0.0;
  const double mu = 1.0 + 2.0 * np * nn / n;
  const double var = (mu - 1.0) * (mu - 2.0) / (n - 1.0);
  return var > 0.0 ? (static_cast<double>(runs) - mu) / std::sqrt(var) : 0.0;
}

GoodnessOfFit assessGoodness(const std::vector<DataPoint>& points, const std::vector<double>& model, int dof,
                             const GoodnessCriterion& criterion) {
  if (points.size() != model.size())
    throw std::invalid_argument("assessGoodness: " + std::to_string(points.size()) + " points but " +
                                std::to_string(model.size()) + " model values");
  if (dof < 1) throw std::invalid_argument("assessGoodness: dof = " + std::to_string(dof) + ", need >= 1");
  GoodnessOfFit g;
  g.dof = dof;
  std::vector<double> z(points.size());
  std::map<int, CaseResiduals> cases;
  for (std::size_t k = 0; k < points.size(); ++k) {
    z[k] = (points[k].y - model[k]) / points[k].se;
    g.chi2 += z[k] * z[k];
    CaseResiduals& c = cases[points[k].group];
    c.group = points[k].group;
    ++c.n;
    c.mean_z += z[k];
    c.rms_z += z[k] * z[k];
  }
  for (auto& [group, c] : cases) {
    c.mean_z /= static_cast<double>(c.n);
    c.rms_z = std::sqrt(c.rms_z / static_cast<double>(c.n));
    g.by_case.push_back(c);
  }
  g.reduced_chi2 = g.chi2 / dof;
  g.reduced_chi2_limit = 1.0 + criterion.significance * std::sqrt(2.0 / dof);
  g.chi2_ok = g.reduced_chi2 <= g.reduced_chi2_limit;

  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return points[a].x < points[b].x; });
  std::vector<bool> signs;
  for (std::size_t k : order)
    if (z[k] != 0.0) signs.push_back(z[k] > 0.0);
  for (bool s : signs) (s ? g.positive : g.negative) += 1;
  g.runs_z = runsStatistic(signs, &g.runs);
  g.runs_ok = g.runs_z >= -criterion.significance;

  std::ostringstream v;
  if (g.good()) {
    v << "good";
  } else {
    v << "poor:";
    if (!g.chi2_ok) v << " chi2/dof = " << g.reduced_chi2 << " > " << g.reduced_chi2_limit;
    if (!g.runs_ok) v << (g.chi2_ok ? "" : ";") << " " << g.runs << " runs of residual signs along x (z = " << g.runs_z
                      << " < -" << criterion.significance << ")";
  }
  g.verdict = v.str();
  return g;
}

}  // namespace fit
