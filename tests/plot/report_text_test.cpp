// The report's names and texts: macro names LaTeX accepts, escaping, the verify
// table's cells and statuses, the verify and phi tables' counts and cells.
#include <gtest/gtest.h>

#include <cmath>

#include "plot/published_claims.hpp"
#include "plot/report_numbers.hpp"
#include "plot/report_tables.hpp"
#include "plot/report_text.hpp"

namespace {

TEST(ReportText, MacroNamesHoldLettersOnly) {
  EXPECT_EQ(plot::macroName("rep", "bin.phi_low_I.r"), "repBinPhiLowIR");
  EXPECT_EQ(plot::macroName("rep", "mass_rate_D6"), "repMassRateDSix");
  EXPECT_EQ(plot::macroName("cont", "SurfaceVelocityA22.5"), "contSurfaceVelocityATwoTwoFive");
  EXPECT_EQ(plot::gnuplotVariable("incline.profile_theta_19.5.n"), "incline_profile_theta_19_5_n");
}

TEST(ReportText, LatexEscapesSpecialCharacters) {
  EXPECT_EQ(plot::latexEscape("se/|mu| < 5% & a_b"), "se/$|$mu$|$ $<$ 5\\% \\& a\\_b");  // text-mode | is no bar in OT1
  EXPECT_EQ(plot::latexEscape("I <= 0.03"), "I $\\leq$ 0.03");
  EXPECT_EQ(plot::latexEscape("x^2~y"), "x\\textasciicircum{}2\\textasciitilde{}y");
  EXPECT_EQ(plot::latexRange("I > 0.02, se/|mu| < 0.2"), "$I > 0.02$");
  EXPECT_EQ(plot::latexRange("I <= 0.03, se/|phi| < 0.02"), "$I \\le 0.03$");
  EXPECT_EQ(plot::latexRange("all I"), "all $I$");
}

plot::Claim claim(const std::string& name, double value, double relative) {
  plot::Claim c;
  c.name = c.source = c.description = name;
  c.cite = "Sec. II";
  c.claim.value = value;
  c.claim.relative_tolerance = relative;
  return c;
}

TEST(PublishedClaims, ParsesEveryKindAndNamesABadClaim) {
  const auto published = nlohmann::json::parse(R"({"claims": [
    {"name": "a", "source": "x", "kind": "value", "cite": "c", "value": 2.0, "tolerance": {"relative": 0.1}},
    {"name": "b", "source": "y", "kind": "range", "cite": "c", "range": [0.15, 0.35]}]})");
  const std::vector<plot::Claim> claims = plot::publishedClaims(published);
  ASSERT_EQ(claims.size(), 2u);
  EXPECT_DOUBLE_EQ(claims[0].claim.relative_tolerance, 0.1);
  EXPECT_EQ(claims[1].claim.kind, plot::ClaimKind::kRange);
  EXPECT_DOUBLE_EQ(claims[1].claim.upper, 0.35);
  EXPECT_DOUBLE_EQ(plot::publishedValue(published, "x"), 2.0);
  EXPECT_TRUE(std::isnan(plot::publishedValue(published, "y")));  // a range has no single value
  const auto bad = nlohmann::json::parse(R"({"claims": [{"name": "c", "source": "z", "kind": "value", "cite": "c"}]})");
  try {
    plot::publishedClaims(bad);
    FAIL() << "a claim without a value was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("claim 'c'"), std::string::npos) << e.what();
  }
}

TEST(VerifyTable, CountsPassesDeviationsMissingAndPoorFits) {
  std::map<std::string, plot::ReproducedNumber> numbers;
  numbers["pass"] = {2.05, 0.01, 0, 0};
  numbers["deviation"] = {3.0, 0.01, 0, 0};
  numbers["poor"] = {2.0, 0.01, 0, 0, "", "poor: runs z = -4"};
  const std::vector<plot::Comparison> rows = plot::compareAll(
      numbers, {claim("pass", 2.0, 0.1), claim("deviation", 2.0, 0.1), claim("missing", 2.0, 0.1), claim("poor", 2.0, 0.1)});
  EXPECT_EQ(plot::statusText(rows[0]), "pass");
  EXPECT_EQ(plot::statusText(rows[1]), "DEVIATION");
  EXPECT_EQ(plot::statusText(rows[2]), "MISSING");
  EXPECT_EQ(plot::statusText(rows[3]), "pass (poor fit)");
  EXPECT_EQ(plot::reproducedText(rows[0]), "2.05 +- 0.01");
  EXPECT_EQ(plot::toleranceText(rows[0].claim.claim), "10%");
  const plot::TextAndLatex t = plot::verifyTable(rows, "test");
  EXPECT_NE(t.text.find("# 2 of 4 claims within tolerance; 2 deviations listed above (1 missing); 1 from fits"),
            std::string::npos)
      << t.text;
  EXPECT_NE(t.latex.find("\\textbf{pass (poor fit)}"), std::string::npos);
  EXPECT_NE(t.latex.find("2.05 $\\pm$ 0.01"), std::string::npos);
  const plot::TextAndLatex own = plot::verifyTable(rows, "test", "the project's targets");
  EXPECT_NE(own.text.find("vs the project's targets"), std::string::npos);
  EXPECT_NE(own.latex.find("Claim & Target &"), std::string::npos);
}

TEST(PhiTable, ACellGivesValueAndSeOrTheBoundItIsHeldOn) {
  const auto bin = nlohmann::json::parse(R"({"fits": {
    "phi_low_I": {"params": {"phi_m": {"value": 0.62, "se": 0.001}, "r": {"value": 0.3, "se": 0.05},
                             "s": {"value": 1.0, "se": null, "at_bound": "upper"}}}}})");
  const auto incline = nlohmann::json::parse(R"({"fits": {}})");
  plot::Claim published = claim("table1_bin_low_I_r", 0.256, 0.25);
  const plot::TextAndLatex t = plot::phiTable(bin, incline, {published});
  EXPECT_NE(t.text.find("0.3 +- 0.05 [0.256]"), std::string::npos) << t.text;
  EXPECT_NE(t.text.find("1 (upper bound) [n/a]"), std::string::npos) << t.text;
  EXPECT_NE(t.text.find("n/a +- n/a [n/a]"), std::string::npos) << t.text;  // the incline has no phi fit
  EXPECT_NE(t.latex.find("$0.62 \\pm 0.001$ (n/a)"), std::string::npos) << t.latex;
}

TEST(ProtocolTable, TheSteadyAndTheLiteralColumnsWithChiSquaredAndTheirSteadiness) {
  const auto steady = nlohmann::json::parse(R"({"inputs": [1, 2, 3, 4], "included_unsteady": [], "fits": {
    "eta_hat": {"goodness": {"reduced_chi2": 2.0}, "params": {"m": {"value": 2.009, "se": 0.014}, "n": {"value": 1.919, "se": 0.0035}}}}})");
  const auto literal = nlohmann::json::parse(R"({"inputs": [1, 2], "included_unsteady": ["a", "b"], "fits": {
    "eta_hat": {"goodness": {"reduced_chi2": 3.0}, "params": {"m": {"value": 2.5, "se": 0.1}, "n": {"value": 2.05, "se": 0.01}}}}})");
  plot::Claim n = claim("eta_hat_n", 1.922, 0.03);
  n.source = "incline.eta_hat.n";
  const plot::TextAndLatex t = plot::protocolTable(steady, literal, {n});
  EXPECT_NE(t.text.find("steady state (4 cases, steady) | paper's protocol (2 of 2 cases NOT steady)"), std::string::npos)
      << t.text;
  EXPECT_NE(t.text.find("eta_hat n | 1.919 +- 0.0035 (2) | 2.05 +- 0.01 (3) | 1.922"), std::string::npos) << t.text;
  EXPECT_NE(t.text.find("eta_hat m | 2.009 +- 0.014 (2) | 2.5 +- 0.1 (3) | n/a"), std::string::npos) << t.text;
  EXPECT_NE(t.text.find("profile_joint n | n/a (n/a) | n/a (n/a)"), std::string::npos) << t.text;  // no such fit
  const plot::TextAndLatex not_run = plot::protocolTable(steady, nullptr, {n});
  EXPECT_NE(not_run.text.find("paper's protocol (not run)"), std::string::npos) << not_run.text;
  EXPECT_NE(not_run.latex.find("1.919 $\\pm$ 0.0035 (2) & n/a & 1.922"), std::string::npos) << not_run.latex;
}

TEST(VerifyTable, ANumberFromFitsOfCasesNotSteadyIsLabelledSo) {
  const auto fits = nlohmann::json::parse(R"({"included_unsteady": ["x"], "fits": {
    "eta_hat": {"params": {"n": {"value": 1.92, "se": 0.01}}}}})");
  std::map<std::string, plot::ReproducedNumber> numbers;
  numbers["n"] = plot::fitParameter(fits, "eta_hat", "n");
  EXPECT_TRUE(numbers["n"].from_unsteady);
  const std::vector<plot::Comparison> rows = plot::compareAll(numbers, {claim("n", 1.922, 0.1)});
  EXPECT_EQ(plot::statusText(rows[0]), "pass (not steady)");
  EXPECT_NE(plot::verifyTable(rows, "test").latex.find("\\textbf{pass (not steady)}"), std::string::npos);
}

}  // namespace
