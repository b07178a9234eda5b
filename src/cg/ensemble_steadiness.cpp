#include "cg/ensemble_steadiness.hpp"

#include <algorithm>
#include <cmath>

namespace cg {

namespace {

EnsembleSeriesVerdict judge(const std::string& name, const std::vector<std::vector<MemberSeriesDrift>>& members,
                            const dem::SteadyConfig& c) {
  EnsembleSeriesVerdict v;
  v.name = name;
  std::vector<double> rates;
  for (std::size_t m = 0; m < members.size(); ++m) {
    const auto it = std::find_if(members[m].begin(), members[m].end(),
                                 [&](const MemberSeriesDrift& d) { return d.name == name; });
    if (it == members[m].end() || std::isnan(it->rate)) {
      v.undetermined = "member " + std::to_string(m) + " has no measured " + name + " drift";
      return v;
    }
    rates.push_back(it->rate);
  }
  v.members = rates.size();
  if (rates.size() < 2) {
    v.undetermined = std::to_string(rates.size()) + " member(s) measured " + name + ", need >= 2";
    return v;
  }
  double mean = 0.0;
  for (double r : rates) mean += r;
  mean /= static_cast<double>(rates.size());
  double ss = 0.0;
  for (double r : rates) ss += (r - mean) * (r - mean);
  v.mean_rate = mean;
  v.standard_error = std::sqrt(ss / static_cast<double>(rates.size() - 1) / static_cast<double>(rates.size()));
  v.steady = std::fabs(mean) <= c.max_drift_rate + c.significance * v.standard_error;
  return v;
}

}  // namespace

EnsembleVerdict assessEnsembleSteadiness(const std::vector<std::vector<MemberSeriesDrift>>& members,
                                         const dem::SteadyConfig& criterion) {
  std::vector<std::string> names;
  for (const auto& member : members)
    for (const MemberSeriesDrift& d : member)
      if (std::find(names.begin(), names.end(), d.name) == names.end()) names.push_back(d.name);
  EnsembleVerdict verdict;
  verdict.steady = !names.empty();
  for (const std::string& name : names) {
    verdict.series.push_back(judge(name, members, criterion));
    verdict.steady = verdict.steady && verdict.series.back().steady;
  }
  return verdict;
}

}  // namespace cg
