// `make verify` (doc/DESIGN.md Sec. 7, STYLE "a verify step"): one reproduced number against
// the published one, within a stated tolerance. Four kinds of claim:
//   value        |x - x_pub| <= abs + rel |x_pub|
//   upper_bound  x < x_pub (+ abs + rel |x_pub| of slack), e.g. I < 0.15
//   lower_bound  x > x_pub (- the slack), e.g. N2 > 0
//   range        the reproduced [min, max] within abs + rel |end| of each published end,
//                e.g. mu rises from about 0.15 to 0.35 for I < 0.02
// A reproduced value that is missing (NaN) is a deviation, never a pass.
#pragma once
#include <string>

namespace plot {

enum class ClaimKind { kValue, kUpperBound, kLowerBound, kRange };
ClaimKind parseClaimKind(const std::string& text);  // "value", ...; throws std::invalid_argument
std::string toString(ClaimKind kind);

struct PublishedClaim {
  ClaimKind kind = ClaimKind::kValue;
  double value = 0.0;                  // value or bound
  double lower = 0.0, upper = 0.0;     // range ends
  double absolute_tolerance = 0.0;
  double relative_tolerance = 0.0;
};

struct ReproducedNumber {
  double value = 0.0;   // value / bound kinds (NaN = missing)
  double standard_error = 0.0;
  double min = 0.0, max = 0.0;  // range kind
  std::string bound{};          // "lower" or "upper": a fit held this parameter on that bound
  std::string fit_quality{};    // the fit's goodness verdict when it is poor ("poor: ..."), else empty
  bool from_unsteady = false;   // a fit that used cases labelled not steady (fit --include-unsteady)
};

struct Verdict {
  bool passed = false;
  bool available = false;
  double deviation = 0.0;  // value: x - x_pub; bounds: by how much it is violated (<= 0 = inside); range: worst end
};

Verdict compareWithPublished(const PublishedClaim& claim, const ReproducedNumber& reproduced);

}  // namespace plot
