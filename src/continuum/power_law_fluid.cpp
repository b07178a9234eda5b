#include "continuum/power_law_fluid.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace continuum {

namespace {

void require(bool ok, const std::string& field, double value, const std::string& allowed) {
  if (ok) return;
  std::ostringstream message;
  message << "continuum law: " << field << " = " << value << " is outside the allowed range "
          << allowed;
  throw std::invalid_argument(message.str());
}

// phi falls with I (r >= 0, s > 0), so its least value on a branch's range is at the
// range's top. The continuum meets I up to O(1) near the outlet (the DEM's largest I in
// the region of interest is ~0.2): a branch must keep phi a dense granular solid fraction
// there, or the solver divides by a vanishing density (a fit of noisy data, r = 4.8 and
// s = 2, gives phi < 0 at I = 0.36).
constexpr double kLargestCheckedI = 1.0;
constexpr double kLeastSolidFraction = 0.3;

void validateBranch(const SolidFractionBranch& b, const std::string& name, double top_of_range) {
  require(b.phi_m > 0.0 && b.phi_m <= 1.0, name + ".phi_m", b.phi_m, "(0, 1]");
  require(b.r >= 0.0, name + ".r", b.r, "[0, inf)");
  require(b.s > 0.0, name + ".s", b.s, "(0, inf)");
  const double least = b.phi_m - b.r * std::pow(top_of_range, b.s);
  std::ostringstream at;
  at << name << " phi(I = " << top_of_range << ")";
  require(least >= kLeastSolidFraction, at.str(), least, "[0.3, 1]");
}

}  // namespace

void validate(const ContinuumLaw& law) {
  require(law.constants.density > 0.0, "density", law.constants.density, "(0, inf)");
  require(law.constants.diameter > 0.0, "diameter", law.constants.diameter, "(0, inf)");
  require(law.constants.gravity > 0.0, "gravity", law.constants.gravity, "(0, inf)");
  if (law.model == ViscosityModel::kPowerLaw) {
    require(law.viscosity.m > 0.0, "viscosity.m", law.viscosity.m, "(0, inf)");
    // mu = I^(2-n)/m must increase with I, or tan(theta) fixes no I: 0 < n < 2.
    require(law.viscosity.n > 0.0 && law.viscosity.n < 2.0, "viscosity.n", law.viscosity.n, "(0, 2)");
  } else {
    require(law.jop.mu_s > 0.0, "jop.mu_s", law.jop.mu_s, "(0, inf)");
    require(law.jop.mu_m > law.jop.mu_s, "jop.mu_m", law.jop.mu_m, "(mu_s, inf)");
    require(law.jop.I0 > 0.0, "jop.I0", law.jop.I0, "(0, inf)");
  }
  const bool split = !(law.solid_fraction.low.phi_m == law.solid_fraction.high.phi_m &&
                       law.solid_fraction.low.r == law.solid_fraction.high.r &&
                       law.solid_fraction.low.s == law.solid_fraction.high.s);
  require(law.solid_fraction.held_above > 0.0, "solid_fraction.held_above", law.solid_fraction.held_above,
          "(0, inf]");
  const double top = std::min(kLargestCheckedI, law.solid_fraction.held_above);
  validateBranch(law.solid_fraction.low, "solid_fraction.low", split ? std::min(law.solid_fraction.split, top) : top);
  validateBranch(law.solid_fraction.high, "solid_fraction.high", top);
  for (const auto& [k, name] : {std::pair{&law.normal_stress_y, std::string("normal_stress_y")},
                                std::pair{&law.normal_stress_z, std::string("normal_stress_z")}}) {
    require(k->k_0 > 0.0 && k->k_0 < 3.0, name + ".k_0", k->k_0, "(0, 3)");  // P_i > 0, sum 3P
    require(k->k_inf > 0.0 && k->k_inf < 3.0, name + ".k_inf", k->k_inf, "(0, 3)");
    require(k->I_k > 0.0, name + ".I_k", k->I_k, "(0, inf)");
    require(k->held_below >= 0.0 && k->held_below <= k->held_above, name + ".held_below", k->held_below,
            "[0, held_above]");
  }
  require(law.solid_fraction.split >= 0.0, "solid_fraction.split", law.solid_fraction.split,
          "[0, inf)");
}

}  // namespace continuum
