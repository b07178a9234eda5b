#include "continuum/inclined_flow.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace continuum {

namespace {

constexpr double kPi = 3.14159265358979323846;

// 5-point Gauss-Legendre on [-1, 1]: exact for polynomials of degree 9.
constexpr std::array<double, 5> kGaussNodes = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                               0.5384693101056831, 0.9061798459386640};
constexpr std::array<double, 5> kGaussWeights = {0.2369268850561891, 0.4786286704993665,
                                                 0.5688888888888889, 0.4786286704993665,
                                                 0.2369268850561891};

template <class F>
double integrate(F f, double a, double b, int cells) {
  double sum = 0.0;
  const double h = (b - a) / cells;
  for (int c = 0; c < cells; ++c) {
    const double mid = a + (c + 0.5) * h;
    for (std::size_t q = 0; q < kGaussNodes.size(); ++q) {
      sum += kGaussWeights[q] * 0.5 * h * f(mid + 0.5 * h * kGaussNodes[q]);
    }
  }
  return sum;
}

void require(bool ok, const std::string& field, double value, const std::string& allowed) {
  if (ok) return;
  std::ostringstream message;
  message << "inclined flow: " << field << " = " << value << " is outside the allowed range "
          << allowed;
  throw std::invalid_argument(message.str());
}

// The I of the steady layer: the lowest sign change of mu(I) - tan(theta) k_y(I) on a
// log grid over [1e-10, 10], refined by bisection in log I.
double steadyInertialNumber(const ContinuumLaw& law, double tan_theta, double angle_deg) {
  auto excess = [&](double log_i) {
    const double i = std::exp(log_i);
    return frictionOf(law, i) - tan_theta * stressRatio(law.normal_stress_y, i);
  };
  const double lo = std::log(1e-10), hi = std::log(10.0);
  constexpr int kScan = 400;
  for (int k = 0; k < kScan; ++k) {
    double a = lo + (hi - lo) * k / kScan, b = lo + (hi - lo) * (k + 1) / kScan;
    if (!(excess(a) <= 0.0 && excess(b) > 0.0)) continue;
    for (int it = 0; it < 200 && b - a > 1e-14; ++it) {
      const double mid = 0.5 * (a + b);
      (excess(mid) <= 0.0 ? a : b) = mid;
    }
    return std::exp(0.5 * (a + b));
  }
  std::ostringstream message;
  message << "inclined flow: angle_deg = " << angle_deg
          << " gives no steady layer: mu(I) = tan(theta) P_y'/P(I) has no root for I in [1e-10, 10]";
  throw std::invalid_argument(message.str());
}

}  // namespace

InclinedFlowProfile solveInclinedFlow(const ContinuumLaw& law, const InclinedFlowSettings& settings) {
  validate(law);
  require(settings.angle_deg > 0.0 && settings.angle_deg < 90.0, "angle_deg", settings.angle_deg,
          "(0, 90)");
  require(settings.layer_height > 0.0, "layer_height", settings.layer_height, "(0, inf)");
  require(settings.samples >= 2, "samples", settings.samples, "[2, inf)");
  require(settings.quadrature_cells >= 1, "quadrature_cells", settings.quadrature_cells, "[1, inf)");

  const MaterialConstants& c = law.constants;
  const double theta = settings.angle_deg * kPi / 180.0;
  const double height = settings.layer_height;

  InclinedFlowProfile out;
  out.angle_deg = settings.angle_deg;
  out.layer_height = height;
  out.inertial_number = steadyInertialNumber(law, std::tan(theta), settings.angle_deg);
  const double inertial = out.inertial_number;
  out.normal_stress_ratio = stressRatio(law.normal_stress_y, inertial);
  out.friction = std::tan(theta) * out.normal_stress_ratio;
  // phi(z) at depth z = H - y; it depends on y only through I, which the balance fixes.
  auto phi_at_depth = [&](double /*depth*/) { return solidFraction(law.solid_fraction, inertial); };
  out.solid_fraction = phi_at_depth(0.0);

  const int cells = settings.quadrature_cells;
  auto overburden = [&](double depth) {  // int_0^z phi dz' : the weight above depth z per rho g
    return integrate(phi_at_depth, 0.0, depth, cells);
  };
  const double k_y = out.normal_stress_ratio;
  auto shear_rate_at_depth = [&](double depth) {
    const double pressure = c.density * c.gravity * std::cos(theta) * overburden(depth) / k_y;
    return inertial * std::sqrt(pressure / c.density) / c.diameter;
  };
  // v_x(y) = int_{H-y}^{H} gdot(z) dz; with z = s^2 the sqrt(z) behaviour of gdot
  // becomes the smooth integrand 2 s gdot(s^2), which Gauss-Legendre integrates exactly.
  auto velocity_at = [&](double y) {
    const double depth = std::max(height - y, 0.0);
    return integrate([&](double s) { return 2.0 * s * shear_rate_at_depth(s * s); },
                     std::sqrt(depth), std::sqrt(height), cells);
  };

  const int n = settings.samples;
  for (int k = 0; k < n; ++k) {
    const double y = height * k / (n - 1);
    const double depth = height - y;
    const double normal_stress = c.density * c.gravity * std::cos(theta) * overburden(depth);  // sigma_yy
    out.height.push_back(y);
    out.velocity.push_back(velocity_at(y));
    out.shear_rate.push_back(shear_rate_at_depth(depth));
    out.pressure.push_back(normal_stress / k_y);
    out.shear_stress.push_back(std::tan(theta) * normal_stress);
  }
  out.surface_velocity = out.velocity.back();
  // Mass flux per unit width: int_0^H rho phi v dy, by the trapezoidal rule on the samples.
  for (int k = 1; k < n; ++k) {
    const double dy = out.height[k] - out.height[k - 1];
    out.mass_flow_rate_per_width +=
        0.5 * dy * c.density * out.solid_fraction * (out.velocity[k] + out.velocity[k - 1]);
  }
  return out;
}

double appendixVelocity(const ContinuumLaw& law, double angle_deg, double layer_height,
                        double solid_fraction, double height) {
  const MaterialConstants& c = law.constants;
  const double theta = angle_deg * kPi / 180.0;
  const double depth = layer_height - height;
  return 2.0 / (3.0 * c.diameter) *
         std::pow(law.viscosity.m * std::tan(theta), 1.0 / (2.0 - law.viscosity.n)) *
         std::sqrt(c.gravity * solid_fraction * std::cos(theta)) *
         (std::pow(layer_height, 1.5) - std::pow(depth, 1.5));
}

double inertialNumberFactor(double relative_miss, double n) {
  if (!(n < 2.0) || !(relative_miss > -1.0)) {
    throw std::invalid_argument("inertialNumberFactor: needs n < 2 and relative_miss > -1 (n = " + std::to_string(n) +
                                ", relative_miss = " + std::to_string(relative_miss) + ")");
  }
  return std::pow(1.0 + relative_miss, 1.0 / (2.0 - n));
}

double velocityFactor(double miss_inverse_eta_hat, double miss_normal_stress_y, double n) {
  return inertialNumberFactor(miss_inverse_eta_hat, n) * inertialNumberFactor(miss_normal_stress_y, n) /
         std::sqrt(1.0 + miss_normal_stress_y);
}

}  // namespace continuum
