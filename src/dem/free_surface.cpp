#include "dem/free_surface.hpp"

#include <cmath>

namespace dem {

double freeSurfaceHeight(const Particles& p, const std::vector<std::uint8_t>& active, const Domain& domain,
                         const FreeSurfaceDefinition& def) {
  double y_top = def.y_start;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (active[i] && !p.fixed[i]) y_top = std::max(y_top, p.y[i]);
  const std::size_t nslabs = static_cast<std::size_t>((y_top - def.y_start) / def.slab) + 2;
  std::vector<double> volume(nslabs, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!active[i] || p.fixed[i] || p.y[i] < def.y_start) continue;
    const auto k = static_cast<std::size_t>((p.y[i] - def.y_start) / def.slab);
    const double R = p.radius[i];
    volume[k] += 4.0 / 3.0 * M_PI * R * R * R;
  }
  const double slab_volume = def.slab * domain.x_length * domain.z_length;
  double previous_phi = volume[0] / slab_volume;
  if (previous_phi < def.threshold) return def.y_start;
  for (std::size_t k = 1; k < nslabs; ++k) {
    const double phi = volume[k] / slab_volume;
    if (phi < def.threshold) {
      // slab centres at y_start + (k + 1/2) slab; interpolate the crossing
      const double y_prev = def.y_start + (k - 0.5) * def.slab;
      const double frac = (previous_phi - def.threshold) / (previous_phi - phi);
      return y_prev + frac * def.slab;
    }
    previous_phi = phi;
  }
  return y_top;
}

}  // namespace dem
