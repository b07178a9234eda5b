// approach-replay: the spin-up stop rule replayed on stored time series, check by check
// (doc/DESIGN.md Sec. 9): at each check, the trailing window's drift of the mean speed and
// kinetic energy and how far each still has to go (cg/approach.hpp). Runs given in time
// order are joined (a spin-up continued in segments), so that one criterion can be tried
// on a long run without running it again.
#include <cstdio>
#include <string>
#include <vector>

#include "cg/steadiness.hpp"
#include "io/cli.hpp"
#include "io/h5_file.hpp"
#include "io/run_file.hpp"

namespace {

const char* kUsage = R"(approach-replay: the spin-up stop rule replayed on stored time series.

usage: approach-replay RUN.h5... [--window W] [--check C] [--span K] [--origin T]
                      [--max-drift R] [--max-remaining G] [--significance k]
                      [--remaining-significance kg]

  RUN.h5      run files in time order (a spin-up and its continuations); their time
              series are joined, a record earlier than the last one read is dropped
  --window W  the judged trailing window (default 100)
  --check C   judged every C time units (default 20)
  --span K    the approach is fitted over K trailing windows, never the first after the
              origin (default 4)
  --origin T  the start-up time (default: the first record); the first check is at T + 2 W
  --max-drift R, --max-remaining G, --significance k, --remaining-significance kg
              the criterion (default 2e-4, 0.01, 3, 1; steady.* of the configs)

Prints per check: t, then for mean speed and kinetic energy the window mean, the drift
rate and its standard error (% per 100 time units), the fitted asymptote, the remaining
approach and its standard error (%), the fitted relaxation time, D where the drift passes and G where the
remaining approach does; then S where the whole verdict is steady.)";

int run(int argc, char** argv) {
  const io::CommandLine cli(argc, argv, kUsage, {"--window", "--check", "--span", "--origin", "--max-drift", "--max-remaining", "--significance",
                                                     "--remaining-significance"});
  if (cli.positional().empty()) cli.fail("give at least one run file");
  const cg::TimeSeries s = io::readJoinedTimeSeries(cli.positional());
  if (s.time.size() < 2) cli.fail("the runs hold fewer than 2 records");
  const double w = cli.getNumber("--window", 100.0, 0.0, 1e6), c = cli.getNumber("--check", 20.0, 0.0, 1e6);
  const double span = cli.getNumber("--span", 4.0, 1.0, 20.0);  // as steady.approach_windows
  const double origin = cli.getNumber("--origin", s.time.front(), -1e9, 1e9);
  if (!(w > 0.0 && c > 0.0)) cli.fail("--window and --check must be > 0");
  dem::SteadyConfig criterion;
  criterion.window = w;
  criterion.check_interval = c;
  criterion.approach_windows = span;
  criterion.max_drift_rate = cli.getNumber("--max-drift", 2e-4, 0.0, 1.0);
  criterion.max_remaining = cli.getNumber("--max-remaining", 0.01, 0.0, 1.0);
  criterion.significance = cli.getNumber("--significance", 3.0, 0.0, 10.0);
  criterion.remaining_significance = cli.getNumber("--remaining-significance", 1.0, 0.0, 10.0);
  std::printf("#     t | mean speed: mean  drift%%  se%%  asymptote  to-go%%  se%%  tau | kinetic energy: same\n");
  for (double t = origin + 2.0 * w; t <= s.time.back() + 1e-9; t += c) {
    const cg::RunVerdict v =
        cg::assessSteadiness(s, t - w, t, criterion, false, std::max(origin + w, t - span * w));
    std::printf("%7.1f", t);
    for (const std::string name : {"mean_speed", "kinetic_energy"})
      for (const cg::SeriesVerdict& x : v.series) {
        if (x.name != name) continue;
        const cg::ApproachEstimate& a = x.approach;
        const bool drift_ok = x.undetermined.empty() && cg::isSteady(x.drift, criterion);
        std::printf(" | %9.4g %6.2f %5.2f %9.4g %6.2f %5.2f %6.0f %s%s", x.drift.mean, 1e4 * x.drift.rate,
                    1e4 * x.drift.standard_error, a.asymptote, 100.0 * a.remaining, 100.0 * a.remaining_se,
                    a.relaxation_time,
                    drift_ok ? "D" : "-", x.close_enough ? "G" : "-");
      }
    std::printf(" | %s\n", v.steady ? "S" : "-");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return io::runReportingErrors(argc, argv, run); }
