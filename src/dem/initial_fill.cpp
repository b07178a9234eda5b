#include "dem/initial_fill.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "dem/random.hpp"

namespace dem {

void addRandomFill(Particles& p, const FillRegion& region, const ParticleConfig& particles, double spacing,
                   std::uint64_t seed) {
  const int nx = static_cast<int>(region.domain.x_length / spacing);
  const int nz = static_cast<int>(region.domain.z_length / spacing);
  const int per_layer = nx * nz;
  if (per_layer < 1) throw std::invalid_argument("initial fill: box smaller than one lattice spacing");
  const int layers = (particles.count + per_layer - 1) / per_layer;
  if (layers * spacing > 500.0) throw std::invalid_argument("initial fill: too many particles for the base area");

  // Random order of the sites of the lowest `layers` layers, then the first `count`.
  std::vector<int> sites(static_cast<std::size_t>(layers) * per_layer);
  std::iota(sites.begin(), sites.end(), 0);
  CounterRng order(seed, Stream::InitialFill, 0);
  for (std::size_t k = sites.size(); k > 1; --k) std::swap(sites[k - 1], sites[order.below(k)]);
  // Chosen sites in ascending order: particle index then follows height (memory locality).
  std::sort(sites.begin(), sites.begin() + particles.count);

  const double ax = region.domain.x_length / nx, az = region.domain.z_length / nz;
  for (int k = 0; k < particles.count; ++k) {
    const int s = sites[static_cast<std::size_t>(k)];
    const int ix = s % nx, iz = (s / nx) % nz, iy = s / per_layer;
    CounterRng rng(seed, Stream::Diameters, static_cast<std::uint64_t>(k));
    const double d = rng.uniform(particles.diameter_min, particles.diameter_max);
    const double jx = 0.5 * (ax - d), jy = 0.5 * (spacing - d), jz = 0.5 * (az - d);
    const Vec3 r{region.domain.x_lo + (ix + 0.5) * ax + rng.uniform(-jx, jx),
                 region.y_bottom + (iy + 0.5) * spacing + rng.uniform(-jy, jy),
                 region.domain.z_lo + (iz + 0.5) * az + rng.uniform(-jz, jz)};
    p.add(r, d, particles.density);
    CounterRng vel(seed, Stream::InitialVelocity, static_cast<std::uint64_t>(k));
    const std::size_t i = p.size() - 1;
    p.vx[i] = 0.1 * vel.normal();
    p.vy[i] = 0.1 * vel.normal();
    p.vz[i] = 0.1 * vel.normal();
  }
}

}  // namespace dem
