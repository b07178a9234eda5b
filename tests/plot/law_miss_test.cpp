// The law's miss per case, from the fit stage's points and residuals files: synthetic data
// that lie a known fraction off a known law give that fraction back, case by case.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

#include "plot/law_miss.hpp"

namespace plot {
namespace {

struct Files {
  std::string points, residuals;
};

// y = f(x) (1 + miss(case)) (1 + noise), f = 2 x^1.9; residuals (y - f)/se as the fit stage writes them.
Files writeCases(const std::string& stem, const std::vector<std::pair<double, double>>& case_miss, bool break_pairing) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  Files f{(dir / (stem + "_points.dat")).string(), (dir / (stem + "_residuals.dat")).string()};
  std::ofstream p(f.points), r(f.residuals);
  p << "# I 1/eta_hat se case\n";
  r << "# I (y - f)/se case\n";
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.002);
  for (const auto& [control, miss] : case_miss) {
    for (int k = 0; k < 200; ++k) {
      const double x = 0.01 + 0.001 * k, f_x = 2.0 * std::pow(x, 1.9);
      const double y = f_x * (1.0 + miss) * (1.0 + noise(rng)), se = 0.002 * y;
      p << x << " " << y << " " << se << " " << control << "\n";
      r << (break_pairing && k == 5 ? x + 1.0 : x) << " " << (y - f_x) / se << " " << control << "\n";
    }
  }
  return f;
}

TEST(LawMiss, RecoversEachCasesOffsetFromTheLaw) {
  const Files f = writeCases("law_miss_cases", {{19.5, 0.01}, {22.5, -0.004}}, false);
  const std::vector<CaseMiss> miss = lawMissByCase(f.points, f.residuals);
  ASSERT_EQ(miss.size(), 2u);
  EXPECT_EQ(miss[0].control, 19.5);
  EXPECT_EQ(miss[0].points, 200u);
  EXPECT_NEAR(miss[0].relative_miss, 0.01, 5e-4);  // 0.2% noise over 200 points: se 1.4e-4
  EXPECT_NEAR(miss[1].relative_miss, -0.004, 5e-4);
}

TEST(LawMiss, RefusesFilesWhoseRowsDoNotPair) {
  const Files f = writeCases("law_miss_broken", {{20.5, 0.0}}, true);
  EXPECT_THROW(lawMissByCase(f.points, f.residuals), std::runtime_error);
  EXPECT_THROW(lawMissByCase(f.points + ".missing", f.residuals), std::runtime_error);
}

}  // namespace
}  // namespace plot
