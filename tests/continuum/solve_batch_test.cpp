// Bin solves shared out over threads: the outcomes are those of serial solves, in the order
// given, whatever the thread count; a solve that throws is an outcome, not an abort.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "paper_bin_law.hpp"
#include "continuum/sensitivity.hpp"
#include "continuum/solve_batch.hpp"

namespace continuum {
namespace {

std::vector<BinSolveJob> jobs(const ContinuumLaw& law) {
  BinFlowSettings s;
  s.geometry = {24.0, 12.0, 6.0, 8.0};  // small and coarse: the test is about the batch
  s.grid_spacing = 2.0;
  s.max_iterations = 40;
  std::vector<BinSolveJob> j;
  for (double outlet : {6.0, 8.0, 4.0}) {
    s.geometry.outlet_width = outlet;
    j.push_back({&law, s, "D " + std::to_string(outlet)});
  }
  j[1].settings.grid_spacing = 1.0;  // a finer grid starts first, but must come back second
  BinSolveJob bad = j[0];
  bad.settings.geometry.outlet_width = 5.0;  // not a whole number of cells of 2: the solver throws
  bad.label = "bad";
  j.push_back(bad);
  return j;
}

TEST(SolveBatch, OutcomesMatchSerialSolvesInTheirOrderWhateverTheThreads) {
  const ContinuumLaw law = paperBinLaw();
  const std::vector<BinSolveJob> j = jobs(law);
  for (int threads : {1, 2, 3}) {
    std::set<std::string> heard;
    const std::vector<BinSolveOutcome> out =
        solveBinFlows(j, threads, [&](const BinSolveJob& job, const BinSolveOutcome&) { heard.insert(job.label); });
    ASSERT_EQ(out.size(), j.size());
    EXPECT_EQ(heard.size(), j.size()) << "every solve reported once, threads = " << threads;
    for (std::size_t k = 0; k + 1 < j.size(); ++k) {
      const BinFlowResult serial = solveBinFlow(law, j[k].settings);
      ASSERT_TRUE(out[k].result) << j[k].label << ": " << out[k].error;
      EXPECT_EQ(out[k].result->mass_flow_rate, serial.mass_flow_rate) << j[k].label << ", threads = " << threads;
      EXPECT_EQ(out[k].result->u, serial.u);
      EXPECT_EQ(out[k].result->iterations, serial.iterations);
    }
    EXPECT_FALSE(out.back().result);
    EXPECT_NE(out.back().error.find("outlet_width"), std::string::npos) << out.back().error;
  }
  EXPECT_THROW(solveBinFlows(j, 0), std::invalid_argument);
}

TEST(SolveBatch, SensitivityRowsAreRelativeToTheReferenceAndCarryFailures) {
  const ContinuumLaw law = paperBinLaw();
  const std::vector<BinSolveJob> j = jobs(law);
  const std::vector<BinSolveOutcome> out = solveBinFlows(j, 2);
  std::vector<SensitivityVariant> variants = {{"reference", "coulomb", j[0].settings},
                                              {"grid_spacing", "1", j[1].settings},
                                              {"base", "bad", j[3].settings}};
  const std::vector<SensitivityRow> rows = sensitivityRows(variants, {&out[0], &out[1], &out[3]});
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].relative_change, 0.0);
  EXPECT_DOUBLE_EQ(rows[1].relative_change, out[1].result->mass_flow_rate / out[0].result->mass_flow_rate - 1.0);
  EXPECT_TRUE(std::isnan(rows[2].mass_flow_rate));
  EXPECT_FALSE(rows[2].converged);
  EXPECT_FALSE(rows[2].failed.empty());
  EXPECT_THROW(sensitivityRows(variants, {&out[0]}), std::invalid_argument);
}

}  // namespace
}  // namespace continuum
