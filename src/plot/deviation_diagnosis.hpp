// What each deviating claim is due to, measured on the data (doc/DESIGN.md Sec. 7): never by a
// parameter moved toward the published value. Three measurements and the rule each
// applies:
//  - an ROI maximum (I_max, Re_max): the maximum left when the k lowest (or highest)
//    rows of each case's region are dropped, k = 1..3, and, for the incline, the same
//    maximum under the paper's protocol. Due to the region of interest when dropping
//    k <= 3 rows meets the claim; due to the protocol when the paper's protocol does.
//  - a range over single boxes (mu or phi at low I): the range of the weighted means of
//    equal-count bins of I. Due to the boxes' scatter when the binned trend meets the
//    claim; else the trend itself reaches beyond it, and the table says where.
//  - fit parameters whose every parameter is published: the published curve beside the
//    fitted one over the points' x range. Not determined by the data when the two curves
//    differ by less than the points' median standard error there.
// A failed fit gives its reason; any other value with a standard error says by how many
// of them it misses (within 2: statistics); the rest are listed as not diagnosed.
#pragma once
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "io/fit_points.hpp"
#include "plot/published_claims.hpp"
#include "plot/report_numbers.hpp"

namespace plot {

// f over each case's ROI, row by row from its edges (rows: distinct box heights).
struct EdgePeeling {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double max = kNaN;                  // over the whole region
  double max_x = kNaN, max_y = kNaN;  // the box that holds it
  double max_control = kNaN;          // and its case
  int max_row_from_bottom = -1, max_row_from_top = -1;  // 0 = the region's lowest / highest row
  std::vector<double> without_lowest, without_highest;  // [k - 1]: max without the k lowest / highest rows
  std::vector<std::pair<double, double>> case_max;      // (control, max) per case
  std::size_t boxes = 0;
};
EdgePeeling peelRoiEdges(const std::vector<CaseRoi>& cases, const PointFunction& f, int max_rows = 3);

// The weighted means (1/se^2) of `bins` equal-count bins of I over the ROI boxes with
// I in (i_above, i_at_most] and a finite value and se of `quantity`.
struct BinnedTrend {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::size_t boxes = 0;
  double box_min = kNaN, box_max = kNaN, median_se = kNaN;  // single boxes
  double trend_min = kNaN, trend_max = kNaN;                 // bin means
  double trend_min_i_lo = kNaN, trend_min_i_hi = kNaN;       // the I span of the bin holding trend_min
  double trend_max_i_lo = kNaN, trend_max_i_hi = kNaN;
};
BinnedTrend binnedTrend(const std::vector<CaseRoi>& cases, const std::string& quantity, double i_above,
                        double i_at_most, std::size_t bins = 10);

// y = model(x, p) with the fitted and with the published parameters over the points.
struct CurveAgreement {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::size_t points = 0;
  double x_min = kNaN, x_max = kNaN;
  double max_difference = kNaN;  // max over the points' x of |f_published - f_fitted|
  double median_se = kNaN;
  double chi2dof_fitted = kNaN, chi2dof_published = kNaN;
};
using Model = std::function<double(double x, const std::vector<double>& p)>;
CurveAgreement curveAgreement(const std::vector<io::FitPoint>& points, const Model& model,
                              const std::vector<double>& fitted, const std::vector<double>& published);

// The model of a fit of fits.json by its name (phi, phi_low_I, phi_high_I, eta_hat);
// null when the report has none for it.
Model modelOfFit(const std::string& fit);

// The points of every fit of both families that modelOfFit knows, from the points_file
// each fit records; keyed "<family>.<fit>".
std::map<std::string, std::vector<io::FitPoint>> curveFitPoints(const ReportData& data);

struct DeviationDiagnosis {
  std::string claim, description;  // the claim's name and description
  std::string measurement;         // what was measured, with its numbers
  std::string cause;               // region of interest, protocol, statistics, ...
};

struct DiagnosisInputs {
  const ReportData* data = nullptr;
  std::vector<CaseRoi> literal_incline_roi;                  // empty: the paper's protocol not run
  std::map<std::string, std::vector<io::FitPoint>> fit_points;  // "bin.phi_high_I" -> its points
};

// One row per comparison that did not pass.
std::vector<DeviationDiagnosis> diagnoseDeviations(const std::vector<Comparison>& rows, const DiagnosisInputs& in);

}  // namespace plot
