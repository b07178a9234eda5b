#include "cg/steadiness.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cg {

namespace {

struct Window {
  std::vector<double> t, y;
};

Window select(const std::vector<double>& time, const std::vector<double>& values, double t0, double t1) {
  Window w;
  for (std::size_t k = 0; k < time.size() && k < values.size(); ++k)
    if (time[k] >= t0 && time[k] <= t1) {
      w.t.push_back(time[k]);
      w.y.push_back(values[k]);
    }
  return w;
}

std::string windowText(double t0, double t1) {
  return "[" + std::to_string(t0) + ", " + std::to_string(t1) + "]";
}

}  // namespace

Line leastSquaresLine(const std::vector<double>& t, const std::vector<double>& y) {
  const double n = static_cast<double>(t.size());
  double tm = 0.0, ym = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) tm += t[k], ym += y[k];
  tm /= n, ym /= n;
  double stt = 0.0, sty = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    stt += (t[k] - tm) * (t[k] - tm);
    sty += (t[k] - tm) * (y[k] - ym);
  }
  const double slope = stt > 0.0 ? sty / stt : 0.0;
  return {slope, ym - slope * tm, tm};
}

DriftEstimate measureDrift(const std::vector<double>& time, const std::vector<double>& values, double t_start,
                           double t_end, std::size_t batches) {
  if (batches < 3) throw std::invalid_argument("measureDrift: batches = " + std::to_string(batches) + ", need >= 3");
  const Window w = select(time, values, t_start, t_end);
  const std::size_t n = w.t.size();
  if (n < 2 * batches)
    throw std::invalid_argument("measureDrift: " + std::to_string(n) + " records in the window " +
                                windowText(t_start, t_end) + ", need >= " + std::to_string(2 * batches));
  // batch means of consecutive records (the last batch takes the remainder)
  std::vector<double> bt(batches, 0.0), by(batches, 0.0);
  const std::size_t per = n / batches;
  for (std::size_t b = 0; b < batches; ++b) {
    const std::size_t lo = b * per, hi = b + 1 == batches ? n : lo + per;
    for (std::size_t k = lo; k < hi; ++k) bt[b] += w.t[k], by[b] += w.y[k];
    bt[b] /= static_cast<double>(hi - lo);
    by[b] /= static_cast<double>(hi - lo);
  }
  const Line line = leastSquaresLine(bt, by);
  double mean = 0.0;
  for (double v : w.y) mean += v;
  mean /= static_cast<double>(n);
  if (mean == 0.0) throw std::invalid_argument("measureDrift: the window mean is zero, no relative drift");
  double ss = 0.0, stt = 0.0;
  for (std::size_t b = 0; b < batches; ++b) {
    const double r = by[b] - (line.intercept + line.slope * bt[b]);
    ss += r * r;
    stt += (bt[b] - line.t_mean) * (bt[b] - line.t_mean);
  }
  const double se_slope = stt > 0.0 ? std::sqrt(ss / static_cast<double>(batches - 2) / stt) : 0.0;
  return {line.slope / mean, se_slope / std::fabs(mean), mean, n};
}

double correlationTime(const std::vector<double>& time, const std::vector<double>& values, double t_start,
                       double t_end) {
  const Window w = select(time, values, t_start, t_end);
  const std::size_t n = w.t.size();
  if (n < 4) return 0.0;
  const Line line = leastSquaresLine(w.t, w.y);
  std::vector<double> r(n);
  double c0 = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    r[k] = w.y[k] - (line.intercept + line.slope * w.t[k]);
    c0 += r[k] * r[k];
  }
  if (c0 == 0.0) return 0.0;
  const double dt = (w.t.back() - w.t.front()) / static_cast<double>(n - 1);
  double sum = 0.5;
  for (std::size_t lag = 1; lag < n / 2; ++lag) {
    double c = 0.0;
    for (std::size_t k = 0; k + lag < n; ++k) c += r[k] * r[k + lag];
    const double rho = c / c0;
    if (rho < 0.0) break;
    sum += rho;
  }
  return dt * sum;
}

bool isSteady(const DriftEstimate& d, const dem::SteadyConfig& c) {
  return std::fabs(d.rate) <= c.max_drift_rate + c.significance * d.standard_error;
}

bool isCloseEnough(const ApproachEstimate& a, const dem::SteadyConfig& c) {
  return c.max_remaining <= 0.0 || a.remaining <= c.max_remaining + c.remaining_significance * a.remaining_se;
}

RunVerdict assessSteadiness(const TimeSeries& s, double t_start, double t_end, const dem::SteadyConfig& c,
                            bool with_discharge, double approach_start) {
  RunVerdict verdict{t_start, t_end, {}, true};
  const double a0 = std::isfinite(approach_start) ? approach_start : t_start;
  auto add = [&](const std::string& name, const std::vector<double>& t, const std::vector<double>& y) {
    SeriesVerdict v{name, {}, 0.0, false, "", {}, "", true};
    try {
      v.drift = measureDrift(t, y, t_start, t_end);
      v.correlation_time = correlationTime(t, y, t_start, t_end);
      v.steady = isSteady(v.drift, c);
    } catch (const std::invalid_argument& e) {
      v.undetermined = e.what();
    }
    try {
      v.approach = estimateApproach(t, y, a0, t_end);
      v.close_enough = isCloseEnough(v.approach, c);
    } catch (const std::invalid_argument& e) {
      v.approach_undetermined = e.what();
      v.close_enough = c.max_remaining <= 0.0;
    }
    v.steady = v.steady && v.close_enough;
    verdict.steady = verdict.steady && v.steady;
    verdict.series.push_back(v);
  };
  add("kinetic_energy", s.time, s.kinetic_energy);
  add("mean_speed", s.time, s.mean_speed);
  if (with_discharge) {
    std::vector<double> t, rate;
    for (std::size_t k = 1; k < s.time.size() && k < s.discharged_mass.size(); ++k) {
      const double dt = s.time[k] - s.time[k - 1];
      if (dt <= 0.0) continue;
      t.push_back(0.5 * (s.time[k] + s.time[k - 1]));
      rate.push_back((s.discharged_mass[k] - s.discharged_mass[k - 1]) / dt);
    }
    add("discharge_rate", t, rate);
  }
  return verdict;
}

SpinUpMonitor::SpinUpMonitor(const dem::SteadyConfig& criterion, bool with_discharge, double origin_time)
    : criterion_(criterion),
      with_discharge_(with_discharge),
      origin_time_(origin_time),
      next_check_(origin_time + 2.0 * criterion.window) {}

RunVerdict SpinUpMonitor::judge(const TimeSeries& series, double now) const {
  const double w = criterion_.window;
  return assessSteadiness(series, std::max(origin_time_, now - w), now, criterion_, with_discharge_,
                          std::max(origin_time_ + w, now - criterion_.approach_windows * w));
}

bool SpinUpMonitor::check(const TimeSeries& series, double now) {
  if (steady()) return true;
  if (now + 1e-9 < next_check_) return false;
  next_check_ = now + criterion_.check_interval;
  last_ = judge(series, now);
  if (last_.steady) {
    steady_time_ = now;
    return true;
  }
  const double w = criterion_.window;
  if (criterion_.extrapolate_at > 0.0 && !extrapolation_tried_ &&
      now + 1e-9 >= origin_time_ + criterion_.extrapolate_at * w) {
    extrapolation_tried_ = true;
    for (const SeriesVerdict& v : last_.series) {
      if (v.name != "mean_speed" || !v.approach_undetermined.empty() || v.close_enough) continue;
      const double factor = v.approach.asymptote / v.approach.end_value;
      if (!(factor >= 0.5 && factor <= 2.0)) continue;  // no fit to trust that far
      pending_factor_ = extrapolation_factor_ = factor;
      extrapolation_time_ = origin_time_ = now;
      next_check_ = now + 2.0 * w;
    }
  }
  return false;
}

double SpinUpMonitor::takeExtrapolation() {
  const double f = pending_factor_;
  pending_factor_ = 1.0;
  return f;
}

}  // namespace cg
