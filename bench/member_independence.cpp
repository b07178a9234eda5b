// member-independence: are members branched from one spin-up as independent as runs
// from rest (doc/DESIGN.md Sec. 9)? Compares the fields of the same case made both ways, point by
// point inside the material (phi > 0.3, moving and slow apart): the per-run scatter of the
// independent runs against the members' (1 when the members are independent), and
// the z-scores of their means (rms about 1 when both agree and their errors hold).
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>
#include <iostream>
#include <string>
#include <vector>

#include "cg/ensemble_agreement.hpp"
#include "io/cli.hpp"
#include "io/h5_file.hpp"

namespace {

const char* kUsage = R"(member-independence: branched members against independent runs of one case.

usage: member-independence MEMBERS_FIELDS.h5 INDEPENDENT_FIELDS.h5

Both are coarse-grain outputs of the same case (the same grid): the members of make all
(build/<profile>/fields/<case>.h5), and runs of the same config from rest sampled over
the members' window, coarse-grained alike (bench/README.md gives the commands). Prints,
per field, the points compared, the median ratio of per-run scatter (independent /
members), the rms z of the means and the share of |z| > 2; then the same for the mass
flow rate.)";

std::vector<bool> repeatEach(const std::vector<bool>& at_points, std::size_t per_point) {
  std::vector<bool> out;
  for (bool b : at_points) out.insert(out.end(), per_point, b);
  return out;
}

int run(int argc, char** argv) {
  const io::CommandLine cli(argc, argv, kUsage, {});
  if (cli.positional().size() != 2) cli.fail("give the members' and the independent runs' fields files");
  const io::H5Reader members(cli.positional()[0]), independent(cli.positional()[1]);
  const auto runs = [](const io::H5Reader& f) { return static_cast<std::size_t>(f.readScalar("num_runs")); };
  const std::size_t n_members = runs(members), n_independent = runs(independent);
  const std::vector<double> phi = members.readDoubles("mean/phi"), v = members.readDoubles("mean/velocity");
  // inside the material, split at |v| = 0.1 (sqrt(g d)): the slow zones keep their packing
  std::vector<bool> slow(phi.size()), moving(phi.size());
  for (std::size_t k = 0; k < phi.size(); ++k) {
    const double speed = std::sqrt(v[3 * k] * v[3 * k] + v[3 * k + 1] * v[3 * k + 1] + v[3 * k + 2] * v[3 * k + 2]);
    slow[k] = phi[k] > 0.3 && speed < 0.1;
    moving[k] = phi[k] > 0.3 && speed >= 0.1;
  }
  std::printf("# %zu members (%s) against %zu independent runs (%s); points with phi > 0.3\n", n_members,
              cli.positional()[0].c_str(), n_independent, cli.positional()[1].c_str());
  std::printf("%-14s %-12s %8s %16s %8s %10s\n", "# field", "region", "points", "scatter ratio", "rms z", "|z| > 2");
  for (const char* field : {"phi", "velocity", "stress", "fluctuation", "grad_v"}) {
    const std::vector<double> ma = members.readDoubles(std::string("mean/") + field),
                              sa = members.readDoubles(std::string("stderr/") + field),
                              mb = independent.readDoubles(std::string("mean/") + field),
                              sb = independent.readDoubles(std::string("stderr/") + field);
    for (const auto& [region, selected] : {std::pair{"|v| >= 0.1", &moving}, std::pair{"|v| < 0.1", &slow}}) {
      try {
        const cg::EnsembleAgreement r = cg::compareEnsembles({ma, sa, n_members}, {mb, sb, n_independent},
                                                             repeatEach(*selected, ma.size() / phi.size()));
        std::printf("%-14s %-12s %8zu %16.3f %8.3f %9.1f%%\n", field, region, r.points, r.scatter_ratio, r.rms_z,
                    100.0 * r.fraction_beyond_2);
      } catch (const std::invalid_argument&) {
        std::printf("%-14s %-12s %8d\n", field, region, 0);
      }
    }
  }
  const cg::EnsembleAgreement q = cg::compareEnsembles(
      {{members.readScalar("flow/mass_rate_mean")}, {members.readScalar("flow/mass_rate_stderr")}, n_members},
      {{independent.readScalar("flow/mass_rate_mean")}, {independent.readScalar("flow/mass_rate_stderr")},
       n_independent});
  std::printf("%-14s %8zu %16.3f %8.3f   (members %.3f +- %.3f, independent %.3f +- %.3f)\n", "mass_rate", q.points,
              q.scatter_ratio, q.rms_z, members.readScalar("flow/mass_rate_mean"),
              members.readScalar("flow/mass_rate_stderr"), independent.readScalar("flow/mass_rate_mean"),
              independent.readScalar("flow/mass_rate_stderr"));
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return io::runReportingErrors(argc, argv, run); }
