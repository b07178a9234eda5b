#include "fit/data_filter.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fit {

void validate(const PointFilter& filter, const std::string& fit_name) {
  if (std::isnan(filter.x_greater_than) || std::isnan(filter.x_at_most) ||
      !(filter.x_greater_than < filter.x_at_most)) {
    std::ostringstream msg;
    msg << "fit '" << fit_name << "': x_greater_than " << filter.x_greater_than
        << " must be below x_at_most " << filter.x_at_most;
    throw std::invalid_argument(msg.str());
  }
  if (!(filter.max_relative_se > 0.0)) {
    std::ostringstream msg;
    msg << "fit '" << fit_name << "': max_relative_se " << filter.max_relative_se
        << " must be > 0 (0.02 keeps se/|mean| < 2 %)";
    throw std::invalid_argument(msg.str());
  }
}

std::string describe(const PointFilter& filter, const std::string& x_name,
                     const std::string& y_name) {
  std::ostringstream text;
  const bool has_lower = std::isfinite(filter.x_greater_than);
  const bool has_upper = std::isfinite(filter.x_at_most);
  if (has_lower && has_upper) {
    text << filter.x_greater_than << " < " << x_name << " <= " << filter.x_at_most;
  } else if (has_lower) {
    text << x_name << " > " << filter.x_greater_than;
  } else if (has_upper) {
    text << x_name << " <= " << filter.x_at_most;
  } else {
    text << "all " << x_name;
  }
  if (std::isfinite(filter.max_relative_se)) {
    text << ", se/|" << y_name << "| < " << filter.max_relative_se;
  }
  return text.str();
}

std::string summarize(const FilterReport& r) {
  std::ostringstream text;
  text << "kept " << r.n_kept << " of " << r.n_input << " (" << r.n_invalid << " invalid, "
       << r.n_below_range << " below range, " << r.n_above_range << " above range, "
       << r.n_se_too_large << " se too large)";
  return text.str();
}

FilteredPoints applyFilter(const std::vector<DataPoint>& points, const PointFilter& filter) {
  FilteredPoints out;
  out.report.n_input = points.size();
  for (const DataPoint& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.se) || !(p.se > 0.0)) {
      ++out.report.n_invalid;
    } else if (!(p.x > filter.x_greater_than)) {
      ++out.report.n_below_range;
    } else if (!(p.x <= filter.x_at_most)) {
      ++out.report.n_above_range;
    } else if (!(p.se < filter.max_relative_se * std::fabs(p.y))) {
      ++out.report.n_se_too_large;
    } else {
      out.kept.push_back(p);
    }
  }
  out.report.n_kept = out.kept.size();
  return out;
}

}  // namespace fit
