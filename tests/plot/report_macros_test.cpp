// The report's macro file on a small known input: a fit that could not be determined
// says why in its note macro, a determined fit's note is empty.
#include "plot/report_macros.hpp"

#include <gtest/gtest.h>

namespace {

TEST(ReportMacros, AFailedFitSaysWhyItHasNoParameters) {
  plot::MacroInputs m;
  m.data.fits_bin = nlohmann::json::parse(R"({"fits": {
    "eta_bar": {"status": "failed", "params": null, "goodness": null, "parameter_names": ["a", "b"],
                "reason": "the filter (se/|1/eta_bar| < 0.02) left 0 of 10 points"},
    "jop": {"status": "ok", "reason": null, "params": {"mu_s": {"value": 0.38, "se": 0.01}},
            "goodness": {"good": true, "verdict": "good", "reduced_chi2": 1.1}}}})");
  const std::string tex = plot::reportMacros(m).latex;
  EXPECT_NE(tex.find("\\newcommand{\\repBinEtaBarNote}{ (not determined: the filter (se/$|$1/eta\\_bar$|$ $<$ 0.02) "
                     "left 0 of 10 points)}"),
            std::string::npos)
      << tex;
  EXPECT_NE(tex.find("\\newcommand{\\repBinJopNote}{}"), std::string::npos);
  EXPECT_NE(tex.find("\\newcommand{\\repBinEtaBarAPm}{}"), std::string::npos);  // no "n/a" after the value's n/a
  EXPECT_EQ(tex.find("\\newcommand{\\repBinEtaBarA}"), std::string::npos);
  EXPECT_NE(tex.find("\\newcommand{\\repBinEtaBarVerdict}{not assessed}"), std::string::npos);
}

}  // namespace
