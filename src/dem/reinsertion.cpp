#include "dem/reinsertion.hpp"


namespace dem {

std::optional<Vec3> findReinsertionSite(const Particles& p, const std::vector<std::uint8_t>& active, const Domain& domain,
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
  return std::nullopt;
}

}  // namespace dem
