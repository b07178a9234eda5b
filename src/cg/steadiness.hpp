// Steadiness, measured (doc/DESIGN.md Sec. 9): is a diagnostic's trend over a
// window distinguishable from a drift below a stated limit?
//
// The trend is the least-squares slope through K batch means of the window (batch
// means make the error honest for correlation times shorter than a batch), relative
// to the window mean: rate = slope / mean, per unit time. Its standard error comes
// from the scatter of the batch means about the line (K - 2 degrees of freedom).
// A series is steady when |rate| <= max_rate + k se: its drift is no larger than the
// limit beyond k standard errors. The limit, k and the window are stated in the
// config (steady block) and recorded with every verdict.
#pragma once
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "cg/approach.hpp"
#include "cg/run_sampler.hpp"
#include "dem/simulation_config.hpp"

namespace cg {

struct DriftEstimate {
  double rate = 0.0;            // relative change per unit time, slope / mean
  double standard_error = 0.0;  // of rate
  double mean = 0.0;            // over the window
  std::size_t samples = 0;      // records in the window
};

// The least-squares line y = intercept + slope t through the points (slope 0 where every
// t is the same), and the mean of t.
struct Line {
  double slope, intercept, t_mean;
};
Line leastSquaresLine(const std::vector<double>& t, const std::vector<double>& y);

// Throws std::invalid_argument when the window holds fewer than 2 records per batch
// or `batches` < 3, or the mean is zero.
DriftEstimate measureDrift(const std::vector<double>& time, const std::vector<double>& values, double t_start,
                           double t_end, std::size_t batches = 10);

// Integrated autocorrelation time of the series about its least-squares line over
// the window: dt (1/2 + sum_k rho_k), summed until rho_k first drops below zero.
double correlationTime(const std::vector<double>& time, const std::vector<double>& values, double t_start,
                       double t_end);

bool isSteady(const DriftEstimate& drift, const dem::SteadyConfig& criterion);
// The remaining approach within steady.max_remaining + remaining_significance * se
// (always, when max_remaining is 0).
bool isCloseEnough(const ApproachEstimate& approach, const dem::SteadyConfig& criterion);

struct SeriesVerdict {
  std::string name;  // kinetic_energy, mean_speed, discharge_rate
  DriftEstimate drift;
  double correlation_time = 0.0;
  bool steady = false;
  std::string undetermined;  // why no drift could be measured (then not steady)
  // how far the series still has to go over the approach span (cg/approach.hpp), or
  // why it could not be estimated; judged where steady.max_remaining > 0
  ApproachEstimate approach;
  std::string approach_undetermined;
  bool close_enough = true;  // isCloseEnough (false where undetermined and judged)
};

struct RunVerdict {
  double t_start = 0.0, t_end = 0.0;
  std::vector<SeriesVerdict> series;
  bool steady = false;  // every series steady
};

// The kinetic energy and mean speed over [t_start, t_end] and, with
// `with_discharge`, the discharge rate (the discharged mass differenced between
// consecutive records). A window too short to measure a drift is not steady, and
// the series' `undetermined` says why. Each series' remaining approach is estimated
// over [approach_start, t_end] (NaN: the window itself); where steady.max_remaining > 0
// a series is steady only when it is close enough as well.
RunVerdict assessSteadiness(const TimeSeries& series, double t_start, double t_end,
                            const dem::SteadyConfig& criterion, bool with_discharge,
                            double approach_start = std::nan(""));

// The stop rule of a spin-up: every steady.check_interval the trailing window is
// judged, the first time two windows after `origin_time`: the start-up transient (a
// fill falling and collapsing) is never inside a judged window, whose residual
// scatter it would inflate into a lenient standard error. The remaining approach is
// estimated over up to steady.approach_windows trailing windows, never the first after
// `origin_time`. With steady.extrapolate_at > 0, a spin-up not steady that many windows
// after its origin is extrapolated once: where the mean speed's remaining approach is
// determined and too far, the caller scales the flow by asymptote / fitted value (taken
// with takeExtrapolation), and the monitor judges afresh from that time, as from a start.
class SpinUpMonitor {
 public:
  SpinUpMonitor(const dem::SteadyConfig& criterion, bool with_discharge, double origin_time);
  // Judges the trailing window when a check is due; true once it is steady.
  bool check(const TimeSeries& series, double now);
  bool steady() const { return steady_time_ >= 0.0; }
  double steadyTime() const { return steady_time_; }  // -1 while not steady
  // The last verdict (empty series before the first check).
  const RunVerdict& lastVerdict() const { return last_; }
  // The trailing-window verdict at `now`, whether a check is due or not.
  RunVerdict judge(const TimeSeries& series, double now) const;
  // The flow's scale factor decided by the last check (1: none); cleared by the call.
  double takeExtrapolation();
  double extrapolationTime() const { return extrapolation_time_; }  // -1: none
  double extrapolationFactor() const { return extrapolation_factor_; }

 private:
  dem::SteadyConfig criterion_;
  bool with_discharge_;
  double origin_time_, next_check_;
  double steady_time_ = -1.0;
  bool extrapolation_tried_ = false;
  double extrapolation_time_ = -1.0, extrapolation_factor_ = 1.0, pending_factor_ = 1.0;
  RunVerdict last_;
};

}  // namespace cg
