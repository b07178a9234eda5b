#include "cg/ensemble.hpp"

#include <cmath>
#include <stdexcept>

#include "cg/height_histogram.hpp"
#include "cg/moments.hpp"

namespace cg {

namespace {

// Jackknife replicas of the equal-weight mean: replica r = (R mean - x_r)/(R-1).
std::vector<double> leaveOneOutMeans(const std::vector<std::vector<double>>& per_run,
                                     std::size_t r) {
  const std::size_t R = per_run.size();
  std::vector<double> out(per_run[0].size(), 0.0);
  for (std::size_t s = 0; s < R; ++s) {
    if (s == r) continue;
    for (std::size_t k = 0; k < out.size(); ++k) out[k] += per_run[s][k];
  }
  for (double& x : out) x /= static_cast<double>(R - 1);
  return out;
}

std::vector<double> equalWeightMean(const std::vector<std::vector<double>>& per_run) {
  std::vector<double> out(per_run[0].size(), 0.0);
  for (const auto& run : per_run)
    for (std::size_t k = 0; k < out.size(); ++k) out[k] += run[k];
  for (double& x : out) x /= static_cast<double>(per_run.size());
  return out;
}

EnsembleField linearEnsemble(const std::string& name, std::vector<std::size_t> shape,
                             const std::vector<std::vector<double>>& per_run) {
  EnsembleField f;
  f.name = name;
  f.shape = std::move(shape);
  f.mean = equalWeightMean(per_run);
  const std::size_t R = per_run.size();
  for (std::size_t r = 0; r < R; ++r) {
    const std::vector<double> rep = leaveOneOutMeans(per_run, r);
    f.replicas.insert(f.replicas.end(), rep.begin(), rep.end());
  }
  f.standard_error = jackknifeStandardError(f.replicas, R, f.mean.size());
  return f;
}

}  // namespace

std::vector<double> jackknifeStandardError(const std::vector<double>& replicas, std::size_t runs,
                                           std::size_t size) {
  if (runs < 2 || replicas.size() != runs * size)
    throw std::invalid_argument("jackknife: " + std::to_string(replicas.size()) +
                                " replica values for runs = " + std::to_string(runs) +
                                " x size = " + std::to_string(size) + " (runs must be >= 2)");
  const double R = static_cast<double>(runs);
  std::vector<double> se(size);
  for (std::size_t k = 0; k < size; ++k) {
    double bar = 0.0;
    for (std::size_t r = 0; r < runs; ++r) bar += replicas[r * size + k];
    bar /= R;
    double ss = 0.0;
    for (std::size_t r = 0; r < runs; ++r) {
      const double d = replicas[r * size + k] - bar;
      ss += d * d;
    }
    se[k] = std::sqrt((R - 1.0) / R * ss);  // NaN propagates from any NaN replica
  }
  return se;
}

MeanAndError meanAndJackknifeError(const std::vector<double>& per_run) {
  std::vector<std::vector<double>> runs;
  for (double x : per_run) runs.push_back({x});
  if (runs.size() < 2)
    throw std::invalid_argument("jackknife: runs = " + std::to_string(runs.size()) +
                                ", need >= 2");
  const EnsembleField f = linearEnsemble("value", {}, runs);
  return {f.mean[0], f.standard_error[0]};
}

double windowAverage(const std::vector<double>& time, const std::vector<double>& values,
                     double t_start, double t_end) {
  if (time.size() != values.size())
    throw std::invalid_argument("windowAverage: " + std::to_string(time.size()) + " times but " +
                                std::to_string(values.size()) + " values");
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < time.size(); ++k)
    if (time[k] >= t_start && time[k] <= t_end) {
      sum += values[k];
      ++n;
    }
  if (n == 0)
    throw std::invalid_argument("windowAverage: no sample in the window [" +
                                std::to_string(t_start) + ", " + std::to_string(t_end) + "]");
  return sum / static_cast<double>(n);
}

EnsembleBuilder::EnsembleBuilder(const BoxGrid& grid)
    : grid_(grid),
      grid2d_(grid.zAveraged()),
      sum_3d_(grid.boxCount() * moment::kPerBox, 0.0) {}

void EnsembleBuilder::addRun(const RunSums& run) {
  const std::string which = "run " + std::to_string(runs());
  if (run.moments.size() != sum_3d_.size())
    throw std::invalid_argument(which + ": moments has " + std::to_string(run.moments.size()) +
                                " values, the grid needs " + std::to_string(sum_3d_.size()));
  if (!(run.samples > 0.0))
    throw std::invalid_argument(which + ": samples = " + std::to_string(run.samples) +
                                ", must be > 0");
  if (profiles_.empty()) {
    profile_edges_ = run.profile_edges;
  } else if (run.profile_edges != profile_edges_) {
    throw std::invalid_argument(which + ": profile/y_edges differ from the first run's");
  }
  std::vector<double> per_sample(run.moments.size());
  for (std::size_t k = 0; k < per_sample.size(); ++k) {
    per_sample[k] = run.moments[k] / run.samples;
    sum_3d_[k] += per_sample[k];
  }
  per_sample_2d_.push_back(sumOverZ(grid_, per_sample));
  const double area = grid_.x().period() * grid_.z().period();  // periodic x-z cross-section
  profiles_.push_back(
      numberDensityProfile(run.profile_edges, run.profile_counts, run.samples, area));
  mass_rates_.push_back(run.mass_rate);
  free_surfaces_.push_back(run.free_surface);
}

CaseFields EnsembleBuilder::finish() const {
  const std::size_t R = runs();
  if (R < 2)
    throw std::invalid_argument("ensemble: runs = " + std::to_string(R) +
                                ", need >= 2 for a standard error");
  CaseFields out;
  out.runs = R;

  const std::vector<std::size_t> spatial = {grid2d_.y().count, grid2d_.x().count};
  const Fields mean2d = computeFields(grid2d_, equalWeightMean(per_sample_2d_), 1.0);
  std::vector<Fields> replicas;
  for (std::size_t r = 0; r < R; ++r)
    replicas.push_back(computeFields(grid2d_, leaveOneOutMeans(per_sample_2d_, r), 1.0));
  const std::vector<FieldView> mean_views = fieldViews(mean2d);
  for (std::size_t f = 0; f < mean_views.size(); ++f) {
    EnsembleField field;
    field.name = mean_views[f].name;
    field.shape = spatial;
    field.shape.insert(field.shape.end(), mean_views[f].components.begin(),
                       mean_views[f].components.end());
    field.mean = *mean_views[f].values;
    for (const Fields& rep : replicas) {
      const std::vector<double>& values = *fieldViews(rep)[f].values;
      field.replicas.insert(field.replicas.end(), values.begin(), values.end());
    }
    field.standard_error = jackknifeStandardError(field.replicas, R, field.mean.size());
    out.fields.push_back(std::move(field));
  }

  std::vector<double> mean3d = sum_3d_;
  for (double& x : mean3d) x /= static_cast<double>(R);
  out.fields3d = computeFields(grid_, mean3d, 1.0);

  for (std::size_t k = 0; k + 1 < profile_edges_.size(); ++k)
    out.profile_y.push_back(0.5 * (profile_edges_[k] + profile_edges_[k + 1]));
  out.number_density_profile =
      linearEnsemble("number_density", {profile_edges_.size() - 1}, profiles_);

  std::vector<std::vector<double>> rates;
  for (double m : mass_rates_) rates.push_back({m});
  out.mass_rate = linearEnsemble("mass_rate", {}, rates);
  out.mass_rate_runs = mass_rates_;
  double fs = 0.0;
  for (double h : free_surfaces_) fs += h;
  out.free_surface_mean = fs / static_cast<double>(R);
  return out;
}

}  // namespace cg
