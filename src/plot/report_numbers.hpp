// Every reproduced number that a claim of data/published.json can name (its "source"):
// mass rates and free surfaces per outlet, every fit parameter with its se, bound and
// fit quality, and statistics over the region-of-interest points of the rheology
// (doc/DESIGN.md Sec. 7). Pure functions of data already read (plot/report_inputs reads it).
#pragma once
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "plot/published_comparison.hpp"

namespace plot {

// One case's rheology on its grid: the ROI mask (1 = inside), mean/<quantity> and,
// where the file has it, stderr/<quantity>; each point's box centre; the case's D_o or theta.
struct CaseRoi {
  std::vector<std::int64_t> roi;
  std::map<std::string, std::vector<double>> mean;  // always holds "I"
  std::map<std::string, std::vector<double>> se;
  std::vector<double> x, y;  // empty when not read
  double control = std::numeric_limits<double>::quiet_NaN();
};

struct RoiStats {
  double min = std::numeric_limits<double>::quiet_NaN(), max = min, mean = min;
  std::size_t count = 0;
};

using PointFunction = std::function<double(const std::map<std::string, double>&)>;
// f over the ROI points of every case with I in (i_above, i_at_most]; non-finite
// values of f are skipped.
RoiStats roiStats(const std::vector<CaseRoi>& cases, const PointFunction& f, double i_above = -1e300,
                  double i_at_most = 1e300);

// A fit's parameter from fits.json, found key by key (fit names may hold dots,
// "profile_theta_19.5"): value, se, the bound it is held on, and the fit's verdict
// when the fit is poor. Missing entries are NaN.
ReproducedNumber fitParameter(const nlohmann::json& fits, const std::string& fit, const std::string& param);

struct BinFlow {
  double outlet_width = 0.0, mass_rate = 0.0, mass_rate_se = 0.0, free_surface = 0.0;
};

struct ReportData {
  std::vector<BinFlow> bin_flows;
  nlohmann::json fits_bin, fits_incline;
  std::vector<CaseRoi> bin_roi, incline_roi;
};

// The maxima over ROI boxes that claims name: key, family ("bin" or "incline"), quantity.
struct RoiMaximumKey {
  std::string key, family, quantity;
};
std::vector<RoiMaximumKey> roiMaximumKeys();

// The ranges over ROI boxes that claims name: key, quantity and I window (i_above, i_at_most].
struct RoiRangeKey {
  std::string key, quantity;
  double i_above = -1e300, i_at_most = 1e300;
};
std::vector<RoiRangeKey> roiRangeKeys();

// The quantities the ROI numbers need from each family's rheology (besides I).
std::vector<std::string> binRoiQuantities();

// Keys: mass_rate_D<D>, free_surface_D<D>, <family>.<fit>.<param>, <family>.Re_max,
// bin.I_max, bin.Re_G_max, bin.mu_range_I_below_0.02, bin.phi_range_I_at_most_0.03,
// bin.N1_mean, bin.N2_mean, bin.P_x_over_P_y_mean, bin.P_z_over_P_y_mean,
// bin.u_x_over_u_y_mean, bin.u_z_over_u_y_mean, incline.I_max.
std::map<std::string, ReproducedNumber> reproducedNumbers(const ReportData& data);

}  // namespace plot
