#include "dem/reinsertion.hpp"

#include <stdexcept>
#include <string>

namespace dem {

Vec3 findReinsertionSite(const Particles& p, const std::vector<std::uint8_t>& active, const Domain& domain,
                         double radius, double free_surface, const ReinsertionParameters& params,
                         CounterRng& rng) {
  for (int attempt = 0; attempt < params.max_attempts; ++attempt) {
    const Vec3 site{domain.x_lo + rng.uniform() * domain.x_length,
                    free_surface + rng.uniform(params.min_height, params.max_height),
                    domain.z_lo + rng.uniform() * domain.z_length};
    bool free = true;
    for (std::size_t j = 0; j < p.size() && free; ++j) {
      if (!active[j]) continue;
      const double dy = p.y[j] - site.y;
      const double rc = radius + p.radius[j];
      if (std::fabs(dy) >= rc) continue;
      const Vec3 d = domain.separation(site, p.position(j));
      free = dot(d, d) >= rc * rc;
    }
    if (free) return site;
  }
  throw std::runtime_error("re-insertion found no free site in " + std::to_string(params.max_attempts) +
                           " draws between " + std::to_string(free_surface + params.min_height) + " and " +
                           std::to_string(free_surface + params.max_height));
}

}  // namespace dem
