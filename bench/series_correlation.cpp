// series-correlation: how slowly a run's mean speed and kinetic energy forget (doc/DESIGN.md
// Sec. 9). Over a steady span of one long run (segments joined in time order): the
// autocorrelation at a range of lags, and the scatter of block means against the block's
// length. Where the blocks' integrated time L sd^2 / (2 var) stops growing, L is longer than
// the slowest correlation time and that plateau is it; members that share a state share
// every mode slower than their decorrelation time, and the block sd at the members' window
// length is the scatter their own standard error leaves out.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cg/steadiness.hpp"
#include "io/cli.hpp"
#include "io/h5_file.hpp"
#include "io/run_file.hpp"

namespace {

const char* kUsage = R"(series-correlation: the slowest correlation time of a long run's series.

usage: series-correlation RUN.h5... --from T0 [--to T1] [--detrend]

  RUN.h5     run files in time order (a run and its continuations); their time series
             are joined, a record earlier than the last one read is dropped
  --from T0  start of the span (a time the run is judged steady from)
  --to T1    end of the span (default: the last record)
  --detrend  take the span's least-squares line out first (default: its mean only)

Prints, for mean speed and kinetic energy: the span's mean and sd, the integrated
autocorrelation time about the span's line summed to the first negative coefficient (what
the spin-up's verdict records, cg/steadiness.hpp), the autocorrelation at
lags of 1 to 200 time units, and per block length L (5 to 200) the number of blocks,
the sd of their means relative to the span's mean (%), and L sd^2 / (2 var), the
integrated correlation time the blocks imply.)";

struct Span {
  std::vector<double> t, y;
};

double mean(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

double variance(const std::vector<double>& x) {
  const double m = mean(x);
  double s = 0.0;
  for (double v : x) s += (v - m) * (v - m);
  return s / static_cast<double>(x.size() - 1);
}

// The span's records about their mean or, with `detrend`, about their least-squares line.
std::vector<double> residuals(const Span& s, bool detrend) {
  const double my = mean(s.y);
  const cg::Line line = detrend ? cg::leastSquaresLine(s.t, s.y) : cg::Line{0.0, my, 0.0};
  std::vector<double> r(s.y.size());
  for (std::size_t k = 0; k < r.size(); ++k) r[k] = s.y[k] - (line.intercept + line.slope * s.t[k]);
  return r;
}

void report(const char* name, const Span& s, bool detrend) {
  const std::vector<double> r = residuals(s, detrend);
  const double m = mean(s.y), var = variance(r);
  const double dt = (s.t.back() - s.t.front()) / static_cast<double>(s.t.size() - 1);
  std::printf("%s: mean %.6g, sd %.3g %%, integrated time (about the line) %.2f\n", name, m,
              100.0 * std::sqrt(var) / m, cg::correlationTime(s.t, s.y, s.t.front(), s.t.back()));
  std::printf("  autocorrelation:");
  for (double lag : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0}) {
    const auto l = static_cast<std::size_t>(std::lround(lag / dt));
    if (l == 0 || l >= r.size() / 2) continue;
    double c = 0.0;
    for (std::size_t k = 0; k + l < r.size(); ++k) c += r[k] * r[k + l];
    std::printf("  %g: %.3f", lag, c / static_cast<double>(r.size() - l) / var);
  }
  std::printf("\n  block  blocks  sd of means %%  implied time\n");
  for (double length : {5.0, 10.0, 15.0, 25.0, 50.0, 100.0, 200.0}) {
    const auto per = static_cast<std::size_t>(std::lround(length / dt));
    const std::size_t blocks = per > 0 ? r.size() / per : 0;
    if (blocks < 3) continue;
    std::vector<double> means;
    for (std::size_t b = 0; b < blocks; ++b) {
      double sum = 0.0;
      for (std::size_t k = b * per; k < (b + 1) * per; ++k) sum += r[k];
      means.push_back(sum / static_cast<double>(per));
    }
    const double vb = variance(means);
    std::printf("  %5g  %6zu  %13.3f  %12.1f\n", length, blocks, 100.0 * std::sqrt(vb) / m, length * vb / (2.0 * var));
  }
}

int run(int argc, char** argv) {
  const io::CommandLine cli(argc, argv, kUsage, {"--from", "--to"}, {"--detrend"});
  if (cli.positional().empty()) cli.fail("give at least one run file");
  const cg::TimeSeries joined = io::readJoinedTimeSeries(cli.positional());
  if (joined.time.size() < 2) cli.fail("the runs hold fewer than 2 records");
  const double t0 = cli.getNumber("--from", joined.time.front(), joined.time.back());
  const double t1 = cli.getNumber("--to", joined.time.back(), t0, joined.time.back());
  Span speed, energy;
  for (std::size_t k = 0; k < joined.time.size(); ++k) {
    if (joined.time[k] < t0 || joined.time[k] > t1) continue;
    speed.t.push_back(joined.time[k]), speed.y.push_back(joined.mean_speed[k]);
    energy.t.push_back(joined.time[k]), energy.y.push_back(joined.kinetic_energy[k]);
  }
  if (speed.t.size() < 20) cli.fail("the span [--from, --to] holds fewer than 20 records");
  const bool detrend = cli.has("--detrend");
  std::printf("# %zu records over t = %g-%g%s\n", speed.t.size(), speed.t.front(), speed.t.back(),
              detrend ? ", least-squares line taken out" : "");
  report("mean speed", speed, detrend);
  report("kinetic energy", energy, detrend);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return io::runReportingErrors(argc, argv, run); }
