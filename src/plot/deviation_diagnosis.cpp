#include "plot/deviation_diagnosis.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "fit/power_law.hpp"
#include "fit/solid_fraction_law.hpp"
#include "io/number_text.hpp"

namespace plot {

namespace {

using io::significant;
using nlohmann::json;

std::string num(double x) { return significant(x, 3); }

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// box k's means, and its case's control (D_o or theta) as "control"
std::map<std::string, double> pointAt(const CaseRoi& c, std::size_t k) {
  std::map<std::string, double> p;
  for (const auto& [q, values] : c.mean) p[q] = values[k];
  p["control"] = c.control;
  return p;
}

bool passes(const PublishedClaim& claim, double value) {
  return compareWithPublished(claim, {value, std::nan(""), value, value}).passed;
}

std::string controlText(const std::string& family, double control) {
  return (family == "bin" ? "D_o = " : "theta = ") + num(control);
}

// "bin.I_max" -> (family, f) for the ROI maxima the claims name.
struct RoiMaximum {
  std::string family;
  PointFunction f;
};

std::map<std::string, RoiMaximum> roiMaxima(const ReportData& data) {
  const double density = io::numberOrNaN(io::atPath(data.fits_bin, "settings.constants.density"));
  auto value = [](const std::string& q) {
    return [q](const std::map<std::string, double>& p) { return p.count(q) ? p.at(q) : std::nan(""); };
  };
  // Re = rho v D_o / eta over the region (paper Sec. III.C; the fit stage's derived.reynolds)
  auto reynolds = [density](const std::map<std::string, double>& p) {
    if (!p.count("speed") || !p.count("eta") || !p.count("control") || !(p.at("eta") > 0.0)) return std::nan("");
    return density * p.at("speed") * p.at("control") / p.at("eta");
  };
  std::map<std::string, RoiMaximum> maxima = {{"bin.Re_max", {"bin", reynolds}}};
  for (const RoiMaximumKey& k : roiMaximumKeys()) maxima[k.key] = {k.family, value(k.quantity)};
  return maxima;
}

DeviationDiagnosis roiMaximumDiagnosis(const Comparison& c, const RoiMaximum& m, const DiagnosisInputs& in) {
  const std::vector<CaseRoi>& cases = m.family == "bin" ? in.data->bin_roi : in.data->incline_roi;
  const EdgePeeling e = peelRoiEdges(cases, m.f);
  DeviationDiagnosis d{c.claim.name, c.claim.description, "", ""};
  std::string per_case;
  for (const auto& [control, max] : e.case_max)
    per_case += (per_case.empty() ? "" : ", ") + num(max) + " (" + controlText(m.family, control) + ")";
  d.measurement = "max per case " + per_case + "; largest at (x, y) = (" + num(e.max_x) + ", " + num(e.max_y) +
                  "), row " + std::to_string(e.max_row_from_bottom + 1) + " of " +
                  std::to_string(e.max_row_from_bottom + e.max_row_from_top + 1) +
                  " from the region's base; without its k = 1, 2, 3 lowest rows: ";
  for (std::size_t k = 0; k < e.without_lowest.size(); ++k) d.measurement += (k ? ", " : "") + num(e.without_lowest[k]);
  d.measurement += "; highest rows: ";
  for (std::size_t k = 0; k < e.without_highest.size(); ++k) d.measurement += (k ? ", " : "") + num(e.without_highest[k]);
  for (const auto* side : {&e.without_lowest, &e.without_highest}) {
    for (std::size_t k = 0; k < side->size(); ++k) {
      if (!passes(c.claim.claim, (*side)[k])) continue;
      const std::string edge = side == &e.without_lowest ? "lowest" : "highest";
      d.cause = "region of interest: only its " + (k ? std::to_string(k + 1) + " " + edge + " rows reach" : edge + " row reaches") +
                " beyond the claim";
      return d;
    }
  }
  if (m.family == "incline" && !in.literal_incline_roi.empty()) {
    const EdgePeeling literal = peelRoiEdges(in.literal_incline_roi, m.f);
    std::string literal_cases;
    for (const auto& [control, max] : literal.case_max)
      literal_cases += (literal_cases.empty() ? "" : ", ") + num(max) + " (" + controlText(m.family, control) + ")";
    std::size_t beyond = 0, boxes = 0;
    for (const CaseRoi& roi : cases) {
      if (roi.control != e.max_control) continue;
      for (std::size_t k = 0; k < roi.roi.size(); ++k) {
        if (roi.roi[k] != 1) continue;
        const double x = m.f(pointAt(roi, k));
        if (!std::isfinite(x)) continue;
        ++boxes;
        beyond += passes(c.claim.claim, x) ? 0 : 1;
      }
    }
    d.measurement += "; " + std::to_string(beyond) + " of " + std::to_string(boxes) + " boxes at " +
                     controlText(m.family, e.max_control) + " beyond the claim; the paper's protocol: " + literal_cases;
    if (passes(c.claim.claim, literal.max)) {
      d.cause = "protocol: the steady layer lies beyond the claim, the paper's (sampled while speeding up) within it";
      return d;
    }
  }
  d.cause = m.family == "incline" && in.literal_incline_roi.empty()
                ? "not explained by the region's edges; the paper's protocol not run (make PROTOCOL=literal)"
                : "not explained by the region's edges or the protocol";
  return d;
}

DeviationDiagnosis rangeDiagnosis(const Comparison& c, const RoiRangeKey& key, const ReportData& data) {
  const BinnedTrend t = binnedTrend(data.bin_roi, key.quantity, key.i_above, key.i_at_most);
  DeviationDiagnosis d{c.claim.name, c.claim.description, "", ""};
  d.measurement = "single boxes " + num(t.box_min) + " to " + num(t.box_max) + " (" + std::to_string(t.boxes) +
                  " boxes, median se " + num(t.median_se) + "); means of 10 equal-count bins of I: " + num(t.trend_min) +
                  " (I = " + num(t.trend_min_i_lo) + "-" + num(t.trend_min_i_hi) + ") to " + num(t.trend_max) + " (I = " +
                  num(t.trend_max_i_lo) + "-" + num(t.trend_max_i_hi) + ")";
  const bool trend_passes = compareWithPublished(c.claim.claim, {std::nan(""), std::nan(""), t.trend_min, t.trend_max}).passed;
  d.cause = trend_passes ? "statistics: the extremes are single boxes' scatter; the binned trend meets the claim"
                         : "partly statistics: the binned trend itself reaches beyond the claim (see the bins' I span)";
  return d;
}

// "bin.phi_high_I.phi_m" -> ("bin", "phi_high_I", "phi_m"), the fit found in fits.json
// (fit names may hold dots).
bool splitFitSource(const std::string& source, const ReportData& data, std::string& family, std::string& fit) {
  const std::size_t dot = source.find('.');
  if (dot == std::string::npos) return false;
  family = source.substr(0, dot);
  const json& fits = family == "bin" ? data.fits_bin : data.fits_incline;
  const std::size_t last = source.rfind('.');
  if (last <= dot) return false;
  fit = source.substr(dot + 1, last - dot - 1);
  return io::atPath(fits, "fits").is_object() && fits.at("fits").contains(fit);
}

DeviationDiagnosis fitDiagnosis(const Comparison& c, const std::vector<Comparison>& all, const std::string& family,
                                const std::string& fit, const DiagnosisInputs& in) {
  const json& fits = family == "bin" ? in.data->fits_bin : in.data->fits_incline;
  const json& entry = fits.at("fits").at(fit);
  DeviationDiagnosis d{c.claim.name, c.claim.description, "", ""};
  if (entry.value("status", "") == "failed") {
    d.measurement = entry.value("reason", std::string("no reason recorded"));
    d.cause = "not determined by the data";
    return d;
  }
  if (!c.reproduced.bound.empty()) {
    d.measurement = "held on its " + c.reproduced.bound + " bound";
    d.cause = "not determined by the data";
    return d;
  }
  const Model model = modelOfFit(fit);
  const auto points = in.fit_points.find(family + "." + fit);
  std::vector<double> fitted, published;
  const json names = io::atPath(entry, "parameter_names");
  if (names.is_array()) {
    for (const json& name : names) {
      const std::string source = family + "." + fit + "." + name.get<std::string>();
      fitted.push_back(io::numberOrNaN(io::atPath(entry, "params." + name.get<std::string>() + ".value")));
      double value = std::nan("");
      for (const Comparison& other : all)
        if (other.claim.source == source && other.claim.claim.kind == ClaimKind::kValue) value = other.claim.claim.value;
      published.push_back(value);
    }
  }
  const bool complete = !published.empty() && std::all_of(published.begin(), published.end(), [](double v) { return std::isfinite(v); });
  if (!model || points == in.fit_points.end() || !complete) {
    d.measurement = !complete ? "the paper does not give every parameter of this fit" : "no curve comparison for this fit";
    d.cause = "not diagnosed";
    return d;
  }
  const CurveAgreement a = curveAgreement(points->second, model, fitted, published);
  d.measurement = "over " + entry.value("x", std::string("x")) + " = " + num(a.x_min) + "-" + num(a.x_max) + " (" +
                  std::to_string(a.points) + " points) the published curve differs from the fitted one by at most " +
                  num(a.max_difference) + " (points' median se " + num(a.median_se) + "); chi2/dof " +
                  num(a.chi2dof_published) + " published, " + num(a.chi2dof_fitted) + " fitted";
  d.cause = a.max_difference <= a.median_se
                ? "not determined by the data: both parameter sets draw the same curve within the errors"
                : "the data: the published curve misses these points";
  return d;
}

}  // namespace

EdgePeeling peelRoiEdges(const std::vector<CaseRoi>& cases, const PointFunction& f, int max_rows) {
  EdgePeeling e;
  e.without_lowest.assign(static_cast<std::size_t>(max_rows), EdgePeeling::kNaN);
  e.without_highest = e.without_lowest;
  auto raise = [](double& m, double x) { m = std::isfinite(m) ? std::max(m, x) : x; };
  for (const CaseRoi& c : cases) {
    std::set<double> rows;
    for (std::size_t k = 0; k < c.roi.size(); ++k)
      if (c.roi[k] == 1) rows.insert(c.y.at(k));
    const std::vector<double> heights(rows.begin(), rows.end());
    double case_max = EdgePeeling::kNaN;
    for (std::size_t k = 0; k < c.roi.size(); ++k) {
      if (c.roi[k] != 1) continue;
      const double x = f(pointAt(c, k));
      if (!std::isfinite(x)) continue;
      ++e.boxes;
      raise(case_max, x);
      const int from_bottom = static_cast<int>(std::lower_bound(heights.begin(), heights.end(), c.y[k]) - heights.begin());
      const int from_top = static_cast<int>(heights.size()) - 1 - from_bottom;
      if (!(x <= e.max)) {
        e.max = x;
        e.max_x = c.x[k];
        e.max_y = c.y[k];
        e.max_control = c.control;
        e.max_row_from_bottom = from_bottom;
        e.max_row_from_top = from_top;
      }
      for (int r = 1; r <= max_rows; ++r) {
        if (from_bottom >= r) raise(e.without_lowest[static_cast<std::size_t>(r - 1)], x);
        if (from_top >= r) raise(e.without_highest[static_cast<std::size_t>(r - 1)], x);
      }
    }
    e.case_max.emplace_back(c.control, case_max);
  }
  return e;
}

BinnedTrend binnedTrend(const std::vector<CaseRoi>& cases, const std::string& quantity, double i_above,
                        double i_at_most, std::size_t bins) {
  struct Box {
    double i, value, se;
  };
  std::vector<Box> boxes;
  for (const CaseRoi& c : cases) {
    const auto values = c.mean.find(quantity), ses = c.se.find(quantity);
    if (values == c.mean.end() || ses == c.se.end()) continue;
    const std::vector<double>& is = c.mean.at("I");
    for (std::size_t k = 0; k < c.roi.size(); ++k) {
      const double i = is[k], v = values->second[k], se = ses->second[k];
      if (c.roi[k] != 1 || !(i > i_above && i <= i_at_most) || !std::isfinite(v) || !(se > 0.0)) continue;
      boxes.push_back({i, v, se});
    }
  }
  BinnedTrend t;
  t.boxes = boxes.size();
  if (boxes.empty() || bins == 0) return t;
  std::sort(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) { return a.i < b.i; });
  std::vector<double> ses;
  for (const Box& b : boxes) {
    t.box_min = std::isfinite(t.box_min) ? std::min(t.box_min, b.value) : b.value;
    t.box_max = std::isfinite(t.box_max) ? std::max(t.box_max, b.value) : b.value;
    ses.push_back(b.se);
  }
  t.median_se = median(ses);
  bins = std::min(bins, boxes.size());
  for (std::size_t b = 0; b < bins; ++b) {
    const std::size_t lo = b * boxes.size() / bins, hi = (b + 1) * boxes.size() / bins;
    double sw = 0.0, swx = 0.0;
    for (std::size_t k = lo; k < hi; ++k) {
      const double w = 1.0 / (boxes[k].se * boxes[k].se);
      sw += w;
      swx += w * boxes[k].value;
    }
    const double mean = swx / sw;
    if (!(mean >= t.trend_min)) {
      t.trend_min = mean;
      t.trend_min_i_lo = boxes[lo].i;
      t.trend_min_i_hi = boxes[hi - 1].i;
    }
    if (!(mean <= t.trend_max)) {
      t.trend_max = mean;
      t.trend_max_i_lo = boxes[lo].i;
      t.trend_max_i_hi = boxes[hi - 1].i;
    }
  }
  return t;
}

CurveAgreement curveAgreement(const std::vector<io::FitPoint>& points, const Model& model, const std::vector<double>& fitted,
                              const std::vector<double>& published) {
  CurveAgreement a;
  a.points = points.size();
  if (points.empty()) return a;
  double chi2_fitted = 0.0, chi2_published = 0.0;
  std::vector<double> ses;
  a.max_difference = 0.0;
  a.x_min = a.x_max = points.front().x;
  for (const io::FitPoint& p : points) {
    const double y_fitted = model(p.x, fitted), y_published = model(p.x, published);
    a.max_difference = std::max(a.max_difference, std::fabs(y_published - y_fitted));
    chi2_fitted += std::pow((p.y - y_fitted) / p.se, 2);
    chi2_published += std::pow((p.y - y_published) / p.se, 2);
    a.x_min = std::min(a.x_min, p.x);
    a.x_max = std::max(a.x_max, p.x);
    ses.push_back(p.se);
  }
  a.median_se = median(ses);
  const double dof = static_cast<double>(points.size()) - static_cast<double>(fitted.size());
  if (dof > 0) {
    a.chi2dof_fitted = chi2_fitted / dof;
    a.chi2dof_published = chi2_published / dof;
  }
  return a;
}

Model modelOfFit(const std::string& fit) {
  if (fit == "phi" || fit == "phi_low_I" || fit == "phi_high_I")
    return [](double x, const std::vector<double>& p) { return fit::SolidFractionLaw{}(p.data(), x, 0); };
  if (fit == "eta_hat")
    return [](double x, const std::vector<double>& p) { return fit::PowerLaw{"m", "n"}(p.data(), x, 0); };
  return nullptr;
}

std::map<std::string, std::vector<io::FitPoint>> curveFitPoints(const ReportData& data) {
  std::map<std::string, std::vector<io::FitPoint>> points;
  for (const auto& [family, fits] : {std::pair<std::string, const json&>{"bin", data.fits_bin}, {"incline", data.fits_incline}}) {
    const json all = io::atPath(fits, "fits");
    if (!all.is_object()) continue;
    for (const auto& [name, fit] : all.items()) {
      const json file = io::atPath(fit, "points_file");
      if (modelOfFit(name) && file.is_string()) points[family + "." + name] = io::readFitPoints(file.get<std::string>());
    }
  }
  return points;
}

std::vector<DeviationDiagnosis> diagnoseDeviations(const std::vector<Comparison>& rows, const DiagnosisInputs& in) {
  std::vector<DeviationDiagnosis> out;
  const std::map<std::string, RoiMaximum> maxima = roiMaxima(*in.data);
  for (const Comparison& c : rows) {
    if (c.verdict.passed) continue;
    const std::string& source = c.claim.source;
    if (maxima.count(source)) {
      out.push_back(roiMaximumDiagnosis(c, maxima.at(source), in));
      continue;
    }
    const std::vector<RoiRangeKey> ranges = roiRangeKeys();
    const auto range = std::find_if(ranges.begin(), ranges.end(), [&](const RoiRangeKey& k) { return k.key == source; });
    if (range != ranges.end()) {
      out.push_back(rangeDiagnosis(c, *range, *in.data));
      continue;
    }
    std::string family, fit;
    if (splitFitSource(source, *in.data, family, fit)) {
      out.push_back(fitDiagnosis(c, rows, family, fit, in));
      continue;
    }
    const double se = c.reproduced.standard_error, miss = c.reproduced.value - c.claim.claim.value;
    if (c.claim.claim.kind == ClaimKind::kValue && se > 0.0 && std::isfinite(miss)) {
      // a measured number with its own standard error: how many of them it misses by
      const double z = miss / se;
      out.push_back({c.claim.name, c.claim.description,
                     "reproduced - published = " + num(miss) + ", " + num(z) + " standard errors",
                     std::fabs(z) <= 2.0 ? "statistics: within 2 standard errors of the published value"
                                         : "not diagnosed: beyond its own errors"});
      continue;
    }
    out.push_back({c.claim.name, c.claim.description, "no measurement for this claim", "not diagnosed"});
  }
  return out;
}

}  // namespace plot
