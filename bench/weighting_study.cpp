// weighting-study: which error model gives the fits honest standard errors (doc/DESIGN.md Sec. 6)?
// Synthetic data made like the DEM's: the power law 1/eta_hat = m I^n, pooled over
// cases (outlets, angles) each offset from the law by a factor 1 + delta_c, delta_c ~
// N(0, case_scatter), with per-point noise at the stated se. Four schemes fit the same
// draws: 1/se^2 weights (errors scaled by chi2/dof), the same in log space, se combined
// with a fitted intrinsic scatter, and 1/se^2 with the delete-one-case jackknife. It
// prints, per scenario and scheme, the bias of n, its rms error, the mean stated SE and
// the coverage (how often |n_fit - n| < SE; 68 % for honest errors).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "fit/error_models.hpp"
#include "fit/least_squares.hpp"
#include "fit/power_law.hpp"

namespace {

// ln y = ln m + n ln x: the power law in log space (p[0] = ln m).
struct LogPowerLaw {
  static constexpr int kNumParameters = 2;
  std::vector<std::string> parameterNames() const { return {"ln_m", "n"}; }
  template <class T>
  T operator()(const T* p, double x, int /*group*/) const {
    return p[0] + p[1] * std::log(x);
  }
};

struct Scenario {
  const char* name;
  std::vector<std::pair<double, double>> case_ranges;  // I range of each case
  double case_scatter;
  double relative_se;
  int points_per_case;
};

struct Tally {
  // n (the exponent) and m (the prefactor; its log for the log-space fit)
  double bias = 0, squared = 0, se = 0;
  int covered = 0, usable = 0;
  void add(double estimate, double stated_se, double truth) {
    if (!std::isfinite(estimate) || !std::isfinite(stated_se)) return;
    ++usable;
    bias += estimate - truth;
    squared += (estimate - truth) * (estimate - truth);
    se += stated_se;
    covered += std::fabs(estimate - truth) < stated_se ? 1 : 0;
  }
  void print(const char* scheme) const {
    const double n = usable;
    std::printf("  %-28s bias %+8.4f  rms %7.4f  mean SE %7.4f  coverage %5.1f %%  (%d fits)\n", scheme, bias / n,
                std::sqrt(squared / n), se / n, 100.0 * covered / n, usable);
  }
};

}  // namespace

int main(int argc, char** argv) {
  const int draws = argc > 1 ? std::atoi(argv[1]) : 400;
  const double m = 2.0, n = 1.9;
  const std::vector<Scenario> scenarios = {
      {"bin-like: 3 outlets over I = 0.003-0.15", {{0.003, 0.15}, {0.003, 0.12}, {0.004, 0.15}}, 0.05, 0.02, 40},
      {"incline-like: 4 angles, each a narrow band of I", {{0.012, 0.02}, {0.018, 0.028}, {0.025, 0.035}, {0.032, 0.045}},
       0.05, 0.02, 40},
      {"no case offsets (the errors alone)", {{0.003, 0.15}, {0.003, 0.12}, {0.004, 0.15}}, 0.0, 0.02, 40},
  };
  const fit::PowerLaw power{"m", "n"};
  const LogPowerLaw log_power;
  std::mt19937_64 rng(20261217);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::printf("weighting-study: %d draws per scenario, 1/eta_hat = %g I^%g\n", draws, m, n);
  for (const Scenario& s : scenarios) {
    Tally plain, logspace, scatter, jackknife, larger, plain_m, jackknife_m, larger_m;
    for (int d = 0; d < draws; ++d) {
      std::vector<fit::DataPoint> points, log_points;
      for (std::size_t c = 0; c < s.case_ranges.size(); ++c) {
        const double offset = 1.0 + s.case_scatter * unit(rng);
        const auto [lo, hi] = s.case_ranges[c];
        for (int k = 0; k < s.points_per_case; ++k) {
          const double x = lo * std::pow(hi / lo, k / (s.points_per_case - 1.0));
          const double exact = offset * m * std::pow(x, n);
          const double se = s.relative_se * exact;
          const double y = exact + se * unit(rng);
          points.push_back({x, y, se, static_cast<int>(c)});
          if (y > 0) log_points.push_back({x, std::log(y), se / y, static_cast<int>(c)});
        }
      }
      fit::FitSpec spec;
      spec.name = "eta_hat";
      spec.initial_guess = {1.5, 1.8};
      const fit::FitResult a = fit::fitWeightedLeastSquares(power, points, spec);
      if (a.status == fit::FitStatus::kOk) {
        const std::vector<double> jk = fit::caseJackknifeErrors(power, points, spec, a.parameters);
        plain.add(a.parameters[1], a.standard_errors[1], n);
        jackknife.add(a.parameters[1], jk[1], n);
        larger.add(a.parameters[1], std::max(a.standard_errors[1], jk[1]), n);
        plain_m.add(a.parameters[0], a.standard_errors[0], m);
        jackknife_m.add(a.parameters[0], jk[0], m);
        larger_m.add(a.parameters[0], std::max(a.standard_errors[0], jk[0]), m);
      }
      fit::FitSpec log_spec = spec;
      log_spec.initial_guess = {std::log(1.5), 1.8};
      const fit::FitResult b = fit::fitWeightedLeastSquares(log_power, log_points, log_spec);
      if (b.status == fit::FitStatus::kOk) logspace.add(b.parameters[1], b.standard_errors[1], n);
      const fit::ScatterFit c = fit::fitWithIntrinsicScatter(power, points, spec);
      if (c.result.status == fit::FitStatus::kOk) scatter.add(c.result.parameters[1], c.result.standard_errors[1], n);
    }
    std::printf("%s (case scatter %g, se %g of y, %d points a case)\n", s.name, s.case_scatter, s.relative_se,
                s.points_per_case);
    plain.print("1/se^2, SE x sqrt(chi2/dof)");
    logspace.print("log space, SE x sqrt(chi2/dof)");
    scatter.print("se + fitted scatter");
    jackknife.print("1/se^2, case jackknife SE");
    larger.print("1/se^2, larger of the two SE");
    std::printf("  and for m:\n");
    plain_m.print("1/se^2, SE x sqrt(chi2/dof)");
    jackknife_m.print("1/se^2, case jackknife SE");
    larger_m.print("1/se^2, larger of the two SE");
  }
  return 0;
}
