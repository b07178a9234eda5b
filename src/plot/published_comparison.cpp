#include "plot/published_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace plot {

ClaimKind parseClaimKind(const std::string& text) {
  if (text == "value") return ClaimKind::kValue;
  if (text == "upper_bound") return ClaimKind::kUpperBound;
  if (text == "lower_bound") return ClaimKind::kLowerBound;
  if (text == "range") return ClaimKind::kRange;
  throw std::invalid_argument("claim kind \"" + text + "\": must be value, upper_bound, lower_bound or range");
}

std::string toString(ClaimKind kind) {
  switch (kind) {
    case ClaimKind::kValue: return "value";
    case ClaimKind::kUpperBound: return "upper_bound";
    case ClaimKind::kLowerBound: return "lower_bound";
    case ClaimKind::kRange: return "range";
  }
  return "?";
}

Verdict compareWithPublished(const PublishedClaim& c, const ReproducedNumber& r) {
  auto slack = [&](double reference) { return c.absolute_tolerance + c.relative_tolerance * std::fabs(reference); };
  Verdict v;
  switch (c.kind) {
    case ClaimKind::kValue:
      v.available = std::isfinite(r.value);
      v.deviation = r.value - c.value;
      v.passed = v.available && std::fabs(v.deviation) <= slack(c.value);
      break;
    case ClaimKind::kUpperBound:
      v.available = std::isfinite(r.value);
      v.deviation = r.value - c.value;
      v.passed = v.available && v.deviation < slack(c.value);
      break;
    case ClaimKind::kLowerBound:
      v.available = std::isfinite(r.value);
      v.deviation = c.value - r.value;
      v.passed = v.available && v.deviation < slack(c.value);
      break;
    case ClaimKind::kRange: {
      v.available = std::isfinite(r.min) && std::isfinite(r.max);
      const double low = r.min - c.lower, high = r.max - c.upper;
      v.deviation = std::fabs(low) > std::fabs(high) ? low : high;
      v.passed = v.available && std::fabs(low) <= slack(c.lower) && std::fabs(high) <= slack(c.upper);
      break;
    }
  }
  return v;
}

}  // namespace plot
