// Which points enter a fit (paper Sec. III.C, doc/DESIGN.md Sec. 5-6): a range in x (the
// paper's "I > 0.02", "I <= 0.03": lower bound exclusive, upper inclusive) and the
// standard-error filter se/|mean| < limit (2 %, 5 % for eta_hat). The limits are data
// (PointFilter, parsed from data/fit.json), never constants here.
// Each excluded point is counted once, under the first reason it fails, in the
// order: invalid (non-finite x, y or se, or se <= 0), below range, above range,
// standard error too large.
#pragma once
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "fit/least_squares.hpp"

namespace fit {

struct PointFilter {
  double x_greater_than = -std::numeric_limits<double>::infinity();  // keep x > this
  double x_at_most = std::numeric_limits<double>::infinity();        // keep x <= this
  double max_relative_se = std::numeric_limits<double>::infinity();  // keep se/|y| < this
};

// Throws std::invalid_argument naming the field when the filter is not usable.
void validate(const PointFilter& filter, const std::string& fit_name);
// e.g. "I > 0.02, se/|mu| < 0.02"
std::string describe(const PointFilter& filter, const std::string& x_name,
                     const std::string& y_name);

struct FilterReport {
  std::size_t n_input = 0;
  std::size_t n_kept = 0;
  std::size_t n_invalid = 0;
  std::size_t n_below_range = 0;
  std::size_t n_above_range = 0;
  std::size_t n_se_too_large = 0;
  std::size_t excluded() const { return n_input - n_kept; }
};
std::string summarize(const FilterReport& report);  // "kept 12 of 40 (3 invalid, ...)"

struct FilteredPoints {
  std::vector<DataPoint> kept;
  FilterReport report;
};

FilteredPoints applyFilter(const std::vector<DataPoint>& points, const PointFilter& filter);

}  // namespace fit
