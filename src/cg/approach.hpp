// How far a series still has to go to where it is heading (doc/DESIGN.md Sec. 9): a
// drift-rate limit lets a slow approach through, since the gap left is about the drift
// rate times the relaxation time. Over a span of the series, the batch means y_k at t_k
// are fitted by an exponential approach
//   y(t) = a + b exp(-(t - t_end) / tau),
// linear in a (the asymptote) and b (minus the gap left at t_end) for each tau. tau is
// scanned on a log grid (span/20 to 50 spans). The gap the span resolves is |b| / |a| at
// the best tau up to the span; its standard error takes in the gap's spread over the tau
// whose chi^2 is within 1 of that fit's (the batch means' scatter about it sets the
// scale). An approach slower than the span reads as about half its drift times the
// span, less than it still has to go. Its upper bound is the largest
// (|b| + se(b)) / |a| among the tau up to the span whose chi^2 is within 1 of the best;
// where a slower approach (tau beyond the span) fits as well and heads further than that
// bound, the estimate is flagged unbounded.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace cg {

struct ApproachEstimate {
  double remaining = 0.0;        // |b| / |a| at the best tau up to the span: the relative gap left at t_end
  double remaining_se = 0.0;     // its standard error, tau's uncertainty included
  double remaining_upper = 0.0;  // its upper bound over the tau the span resolves
  double relaxation_time = 0.0;  // the best tau up to the span
  double asymptote = 0.0;        // a at that tau: where the series is heading
  double end_value = 0.0;        // a + b: the fitted value at t_end
  bool unbounded = false;        // a slower approach, heading further, fits as well
  double t_start = 0.0, t_end = 0.0;
};

// Throws std::invalid_argument when the span holds fewer than 2 records per batch,
// `batches` < 6, or the asymptote is zero.
ApproachEstimate estimateApproach(const std::vector<double>& time, const std::vector<double>& values, double t_start,
                                  double t_end, std::size_t batches = 20);

}  // namespace cg
