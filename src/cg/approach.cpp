#include "cg/approach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cg {
namespace {

// Least squares of y on (1, f): a, b, their covariance up to sigma^2, and the residual sum.
struct TwoTermFit {
  double a = 0.0, b = 0.0, var_b = 0.0, rss = 0.0;  // var_b: (X^T X)^-1_bb
  bool ok = false;
};

TwoTermFit fitTwoTerms(const std::vector<double>& f, const std::vector<double>& y) {
  const double n = static_cast<double>(y.size());
  double sf = 0.0, sff = 0.0, sy = 0.0, sfy = 0.0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    sf += f[k];
    sff += f[k] * f[k];
    sy += y[k];
    sfy += f[k] * y[k];
  }
  const double det = n * sff - sf * sf;
  TwoTermFit r;
  if (!(det > 1e-12 * n * sff)) return r;  // f nearly constant: no curvature to fit
  r.b = (n * sfy - sf * sy) / det;
  r.a = (sy - r.b * sf) / n;
  r.var_b = n / det;
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double e = y[k] - r.a - r.b * f[k];
    r.rss += e * e;
  }
  r.ok = true;
  return r;
}

}  // namespace

ApproachEstimate estimateApproach(const std::vector<double>& time, const std::vector<double>& values, double t_start,
                                  double t_end, std::size_t batches) {
  if (batches < 6)
    throw std::invalid_argument("estimateApproach: batches = " + std::to_string(batches) + ", need >= 6");
  std::vector<double> t, y;
  for (std::size_t k = 0; k < time.size() && k < values.size(); ++k)
    if (time[k] >= t_start && time[k] <= t_end) t.push_back(time[k]), y.push_back(values[k]);
  const std::size_t n = t.size();
  if (n < 2 * batches)
    throw std::invalid_argument("estimateApproach: " + std::to_string(n) + " records in [" + std::to_string(t_start) +
                                ", " + std::to_string(t_end) + "], need >= " + std::to_string(2 * batches));
  std::vector<double> bt(batches, 0.0), by(batches, 0.0);
  const std::size_t per = n / batches;
  for (std::size_t b = 0; b < batches; ++b) {
    const std::size_t lo = b * per, hi = b + 1 == batches ? n : lo + per;
    for (std::size_t k = lo; k < hi; ++k) bt[b] += t[k], by[b] += y[k];
    bt[b] /= static_cast<double>(hi - lo);
    by[b] /= static_cast<double>(hi - lo);
  }
  const double span = bt.back() - bt.front();
  // tau from a twentieth of the span to 50 spans, 200 points a decade (finer than the gap resolves)
  const double tau_min = span / 20.0, tau_max = 50.0 * span;
  const int points = static_cast<int>(std::ceil(200.0 * std::log10(tau_max / tau_min))) + 1;
  std::vector<double> taus;
  std::vector<TwoTermFit> fits;
  std::vector<double> f(batches);
  for (int p = 0; p < points; ++p) {
    const double tau = tau_min * std::pow(tau_max / tau_min, static_cast<double>(p) / (points - 1));
    for (std::size_t b = 0; b < batches; ++b) f[b] = std::exp(-(bt[b] - t_end) / tau);
    taus.push_back(tau);
    fits.push_back(fitTwoTerms(f, by));
  }
  // the tau the span resolves (up to the span), and the relative gap |b| / |a| of a fit
  auto resolved = [&](std::size_t p) { return taus[p] <= span * (1.0 + 1e-12); };
  auto gap = [&](std::size_t p) { return std::fabs(fits[p].b) / std::fabs(fits[p].a); };
  // the best fit over the tau the span resolves, and over every tau (the scale of chi^2)
  std::size_t best_resolved = 0;
  double best_rss = std::numeric_limits<double>::infinity(), resolved_rss = best_rss;
  for (std::size_t p = 0; p < fits.size(); ++p) {
    if (!fits[p].ok) continue;
    best_rss = std::min(best_rss, fits[p].rss);
    if (resolved(p) && fits[p].rss < resolved_rss) resolved_rss = fits[p].rss, best_resolved = p;
  }
  if (!std::isfinite(resolved_rss)) throw std::invalid_argument("estimateApproach: no tau gives a fit");
  const TwoTermFit& fb = fits[best_resolved];
  if (fb.a == 0.0) throw std::invalid_argument("estimateApproach: the fitted asymptote is zero");
  // the scale of chi^2: the scatter of the batch means about the best fit (3 parameters)
  const double sigma2 = std::max(best_rss / static_cast<double>(batches - 3), 1e-300);
  ApproachEstimate e;
  e.t_start = t_start;
  e.t_end = t_end;
  e.relaxation_time = taus[best_resolved];
  e.asymptote = fb.a;
  e.end_value = fb.a + fb.b;
  e.remaining = gap(best_resolved);
  // its error: at the best tau, and the spread of the gap over the tau up to the span
  // whose chi^2 is within 1 of that fit's (the scatter about it sets the scale)
  const double resolved_sigma2 = std::max(resolved_rss / static_cast<double>(batches - 3), 1e-300);
  for (std::size_t p = 0; p < fits.size(); ++p) {
    if (!fits[p].ok || !resolved(p) || (fits[p].rss - resolved_rss) / resolved_sigma2 > 1.0) continue;
    const double shift = gap(p) - e.remaining;
    const double se = std::sqrt(shift * shift + resolved_sigma2 * fits[p].var_b / (fits[p].a * fits[p].a));
    e.remaining_se = std::max(e.remaining_se, se);
  }
  // and the grid's own resolution: half the gap's step to the neighbouring tau
  for (std::size_t p : {best_resolved - 1, best_resolved + 1})
    if (p < fits.size() && fits[p].ok)
      e.remaining_se = std::hypot(e.remaining_se, 0.5 * (gap(p) - e.remaining));
  // the bound over the tau the span resolves (tau <= span); a slower approach the data
  // admit as well, heading further, is flagged
  for (std::size_t p = 0; p < fits.size(); ++p) {
    if (!fits[p].ok || (fits[p].rss - best_rss) / sigma2 > 1.0) continue;
    const double upper = (std::fabs(fits[p].b) + std::sqrt(sigma2 * fits[p].var_b)) / std::fabs(fits[p].a);
    if (resolved(p)) e.remaining_upper = std::max(e.remaining_upper, upper);
    else if (upper > e.remaining_upper) e.unbounded = true;
  }
  return e;
}

}  // namespace cg
