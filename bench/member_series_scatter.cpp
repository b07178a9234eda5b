// member-series-scatter: do the members branched from one spin-up scatter, in their
// window means of kinetic energy and mean speed, as much as blocks of the same length of
// the spin-up's own steady window (doc/DESIGN.md Sec. 9)? A ratio well below 1 would say the members
// still remember the state they share; about 1, that the decorrelation time suffices for
// these series. Fields are not tested here (member-independence does that against runs
// from rest).
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "cg/steadiness.hpp"
#include "io/cli.hpp"
#include "io/h5_file.hpp"
#include "io/manifest.hpp"
#include "io/run_file.hpp"

namespace {

using nlohmann::json;

const char* kUsage = R"(member-series-scatter: branched members against blocks of their spin-up.

usage: member-series-scatter SPINUP.manifest.json MEMBER.manifest.json...

For kinetic energy and mean speed: the standard deviation of the members' window means
(simulate's extra.steadiness) against that of the means of consecutive blocks of the
members' window length over the spin-up's steady window, after the window's least-squares
trend is taken out (the spin-up is steady within its limit, not free of drift). Prints
both, their ratio (members / blocks) and the number of blocks.)";

double standardDeviation(const std::vector<double>& x) {
  double mean = 0.0, sum = 0.0;
  for (double v : x) mean += v / x.size();
  for (double v : x) sum += (v - mean) * (v - mean);
  return std::sqrt(sum / (x.size() - 1));
}

// Means of consecutive blocks of length `block` over [start, end), the linear trend removed.
std::vector<double> detrendedBlockMeans(const std::vector<double>& t, const std::vector<double>& y, double start,
                                        double end, double block) {
  std::vector<double> tw, yw;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= start && t[k] < end) tw.push_back(t[k]), yw.push_back(y[k]);
  const cg::Line line = cg::leastSquaresLine(tw, yw);
  const double slope = line.slope, mt = line.t_mean;
  std::vector<double> means;
  for (double b = start; b + block <= end + 1e-9; b += block) {
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t k = 0; k < tw.size(); ++k)
      if (tw[k] >= b && tw[k] < b + block) sum += yw[k] - slope * (tw[k] - mt), ++n;
    if (n > 0) means.push_back(sum / n);
  }
  return means;
}

int run(int argc, char** argv) {
  const io::CommandLine cli(argc, argv, kUsage, {});
  if (cli.positional().size() < 3) cli.fail("give a spin-up manifest and at least two of its members' manifests");
  const std::string spin_path = cli.positional()[0];
  const io::Manifest spin = io::readVerifiedManifest(spin_path);
  const std::string spin_run = io::outputEndingIn(spin, ".h5", spin_path);
  const json& window = spin.extra.at("steadiness").at("window");
  const double start = window[0].get<double>(), end = window[1].get<double>();
  const cg::TimeSeries series = io::readTimeSeries(io::H5Reader(spin_run));

  std::vector<double> kinetic_energy, mean_speed;
  double length = 0.0;
  for (std::size_t k = 1; k < cli.positional().size(); ++k) {
    const std::string& path = cli.positional()[k];
    const io::Manifest m = io::readVerifiedManifest(path);
    if (m.extra.at("branched_from") != json(spin_run))
      throw std::runtime_error(path + " is not branched from " + spin_run);
    const json& s = m.extra.at("steadiness").at("series");
    kinetic_energy.push_back(s.at("kinetic_energy").at("mean").get<double>());
    mean_speed.push_back(s.at("mean_speed").at("mean").get<double>());
    length = m.extra.at("window")[1].get<double>() - m.extra.at("window")[0].get<double>();
  }
  std::printf("# %zu members of %s (windows of %g); spin-up's steady window %g-%g\n", mean_speed.size(),
              spin_path.c_str(), length, start, end);
  std::printf("%-16s %8s %14s %14s %8s\n", "# series", "blocks", "members sd", "blocks sd", "ratio");
  for (const auto& [name, members, y] : {std::tuple{"kinetic_energy", &kinetic_energy, &series.kinetic_energy},
                                         std::tuple{"mean_speed", &mean_speed, &series.mean_speed}}) {
    const std::vector<double> blocks = detrendedBlockMeans(series.time, *y, start, end, length);
    if (blocks.size() < 2) throw std::runtime_error(spin_path + ": its steady window holds fewer than 2 blocks");
    const double sd_members = standardDeviation(*members), sd_blocks = standardDeviation(blocks);
    std::printf("%-16s %8zu %14.5g %14.5g %8.2f\n", name, blocks.size(), sd_members, sd_blocks,
                sd_members / sd_blocks);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return io::runReportingErrors(argc, argv, run); }
