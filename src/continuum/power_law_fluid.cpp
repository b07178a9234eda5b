#include "continuum/power_law_fluid.hpp"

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

void validateBranch(const SolidFractionBranch& b, const std::string& name) {
  require(b.phi_m > 0.0 && b.phi_m <= 1.0, name + ".phi_m", b.phi_m, "(0, 1]");
  require(b.r >= 0.0, name + ".r", b.r, "[0, inf)");
  require(b.s > 0.0, name + ".s", b.s, "(0, inf)");
}

}  // namespace

void validate(const ContinuumLaw& law) {
  require(law.constants.density > 0.0, "density", law.constants.density, "(0, inf)");
  require(law.constants.diameter > 0.0, "diameter", law.constants.diameter, "(0, inf)");
  require(law.constants.gravity > 0.0, "gravity", law.constants.gravity, "(0, inf)");
  require(law.viscosity.m > 0.0, "viscosity.m", law.viscosity.m, "(0, inf)");
  // mu = I^(2-n)/m must increase with I, or tan(theta) fixes no I: 0 < n < 2.
  require(law.viscosity.n > 0.0 && law.viscosity.n < 2.0, "viscosity.n", law.viscosity.n, "(0, 2)");
  validateBranch(law.solid_fraction.low, "solid_fraction.low");
  validateBranch(law.solid_fraction.high, "solid_fraction.high");
  require(law.solid_fraction.split >= 0.0, "solid_fraction.split", law.solid_fraction.split,
          "[0, inf)");
}

}  // namespace continuum
