// Merging the independent runs of one case (doc/DESIGN.md Sec. 4, ensemble rule).
//
// Each run r contributes its per-sample moments m_r = (moment sums) / S_r; runs
// get equal weight, m = (1/R) sum_r m_r, and the fields are computed from m
// (cg/fields.hpp). Errors come from the delete-one jackknife over runs: replica
// r uses m_(r) = (1/(R-1)) sum_{s != r} m_s, and for any field theta
//   SE^2 = (R-1)/R sum_r (theta_(r) - theta_bar)^2,  theta_bar = mean of replicas,
// which for a linear field equals the usual s/sqrt(R). The x-y fields use the
// moments summed over the periodic z (exact, see cg/fields.hpp); the 3D fields
// are means only. The number density profile n(y) and the mass flow rate are
// merged the same way (equal weight per run, jackknife error).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "cg/box_grid.hpp"
#include "cg/fields.hpp"

namespace cg {

// What one run contributes (read from its run.h5 by the stage).
struct RunSums {
  std::vector<double> moments;         // [n_z, n_y, n_x, K] sums over the samples
  double samples = 0.0;                // S_r
  std::vector<double> profile_edges;   // [nb + 1]
  std::vector<double> profile_counts;  // [nb], summed over the same S_r samples
  double mass_rate = 0.0;              // steady mass flow rate over the sampling window
  double free_surface = 0.0;           // free-surface height, time-averaged over the window
};

// A merged field: shape = spatial shape then components; replicas [R, shape...].
struct EnsembleField {
  std::string name;
  std::vector<std::size_t> shape;
  std::vector<double> mean;
  std::vector<double> standard_error;
  std::vector<double> replicas;
};

struct CaseFields {
  std::size_t runs = 0;
  std::vector<EnsembleField> fields;   // z-averaged, shape [n_y, n_x, ...]
  Fields fields3d;                     // from the mean 3D moments
  std::vector<double> profile_y;       // bin centres [nb]
  EnsembleField number_density_profile;  // shape [nb]
  EnsembleField mass_rate;             // shape {} (one value)
  std::vector<double> mass_rate_runs;  // [R]
  double free_surface_mean = 0.0;      // mean over runs
};

// Mean and jackknife standard error of a set of per-run values (equal weight).
struct MeanAndError {
  double mean;
  double standard_error;
};
MeanAndError meanAndJackknifeError(const std::vector<double>& per_run);

// Element-wise jackknife standard error of R replicas of `size` values each
// ([R, size] row-major). NaN where any replica is NaN.
std::vector<double> jackknifeStandardError(const std::vector<double>& replicas, std::size_t runs,
                                           std::size_t size);

// Mean of `values` over the samples whose time lies in [t_start, t_end]; throws
// std::invalid_argument naming the window when none does.
double windowAverage(const std::vector<double>& time, const std::vector<double>& values,
                     double t_start, double t_end);

// Accumulates runs one at a time (so a 100-run case keeps only the z-summed
// per-run moments in memory) and merges them.
class EnsembleBuilder {
 public:
  explicit EnsembleBuilder(const BoxGrid& grid);
  // Throws std::invalid_argument when the run's arrays do not match the grid or
  // the first run's profile edges, or it has no samples.
  void addRun(const RunSums& run);
  std::size_t runs() const { return mass_rates_.size(); }
  // Throws std::invalid_argument when fewer than 2 runs were added.
  CaseFields finish() const;

 private:
  BoxGrid grid_;
  BoxGrid grid2d_;
  std::vector<std::vector<double>> per_sample_2d_;  // per run, z-summed m_r
  std::vector<double> sum_3d_;                      // sum_r m_r on the 3D grid
  std::vector<double> profile_edges_;
  std::vector<std::vector<double>> profiles_;       // per run n(y)
  std::vector<double> mass_rates_;
  std::vector<double> free_surfaces_;
};

}  // namespace cg
