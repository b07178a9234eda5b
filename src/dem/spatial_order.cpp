#include "dem/spatial_order.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

std::vector<std::size_t> spatialOrder(const Particles& p, const std::vector<std::uint8_t>& active, const Domain& domain,
                                      double cell_size) {
  const std::size_t n = p.size();
  double y_min = 1e300, y_max = -1e300;
  for (std::size_t i = 0; i < n; ++i) {
    if (!active[i]) continue;
    y_min = std::min(y_min, p.y[i]);
    y_max = std::max(y_max, p.y[i]);
  }
  const long ncx = std::max(1L, static_cast<long>(domain.x_length / cell_size));
  const long ncz = std::max(1L, static_cast<long>(domain.z_length / cell_size));
  const long ncy = y_min > y_max ? 1 : static_cast<long>((y_max - y_min) / cell_size) + 1;
  const std::size_t inactive_key = static_cast<std::size_t>(ncx * ncy * ncz);
  std::vector<std::size_t> key(n, inactive_key), start(inactive_key + 2, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (active[i]) {
      const long cx = std::clamp(static_cast<long>((p.x[i] - domain.x_lo) / domain.x_length * ncx), 0L, ncx - 1);
      const long cz = std::clamp(static_cast<long>((p.z[i] - domain.z_lo) / domain.z_length * ncz), 0L, ncz - 1);
      const long cy = std::clamp(static_cast<long>((p.y[i] - y_min) / cell_size), 0L, ncy - 1);
      key[i] = static_cast<std::size_t>((cy * ncz + cz) * ncx + cx);
    }
    ++start[key[i] + 1];
  }
  for (std::size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[start[key[i]]++] = i;
  return order;
}

namespace {

template <typename T>
void permute(const std::vector<std::size_t>& order, std::vector<T>& v, std::vector<T>& scratch) {
  scratch.resize(v.size());
  const std::size_t n = order.size();
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) scratch[k] = v[order[k]];
  v.swap(scratch);
}

}  // namespace

void reorder(const std::vector<std::size_t>& order, Particles& p, std::vector<std::uint8_t>& active) {
  std::vector<double> d;
  for (auto* v : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz, &p.fx, &p.fy, &p.fz, &p.tx, &p.ty,
                  &p.tz, &p.radius, &p.mass, &p.inv_mass, &p.inv_inertia})
    permute(order, *v, d);
  std::vector<std::uint8_t> b;
  permute(order, p.fixed, b);
  permute(order, p.reinserted, b);
  permute(order, active, b);
  std::vector<std::int64_t> ids;
  permute(order, p.id, ids);
}

}  // namespace dem
