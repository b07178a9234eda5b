// Fine histogram of particle-centre heights y, summed over samples, for the
// number density profile n(y) = counts_k / (S dy A) with A the periodic x-z
// area and S the number of samples (doc/DESIGN.md Sec. 8, fig8; layering at theta = 22.5).
// Bin k covers [y_lo + k dy, y_lo + (k+1) dy); heights outside are skipped.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cg {

class HeightHistogram {
 public:
  // Throws std::invalid_argument unless y_hi > y_lo and 0 < bin_width <= y_hi - y_lo.
  HeightHistogram(double y_lo, double y_hi, double bin_width = 0.05);

  // The heights y[j] of the n points, or of those with include[j] != 0.
  void addHeights(std::size_t n, const double* y, const std::uint8_t* include = nullptr);
  void endSample() { ++samples_; }

  const std::vector<double>& edges() const { return edges_; }    // [nb + 1]
  const std::vector<double>& counts() const { return counts_; }  // [nb]
  std::size_t samples() const { return samples_; }
  // Sets the counts and sample count from a checkpoint (same binning; throws otherwise).
  void restore(std::vector<double> counts, std::size_t samples);

 private:
  std::vector<double> edges_;
  std::vector<double> counts_;
  double y_lo_, bin_width_;
  std::size_t samples_ = 0;
};

// n(y) of one run: counts / (samples dy area), dy from the edges.
std::vector<double> numberDensityProfile(const std::vector<double>& edges,
                                         const std::vector<double>& counts, double samples,
                                         double area);

}  // namespace cg
