#include "dem/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dem {

void NeighbourList::build(const Particles& p, const std::vector<std::uint8_t>& active,
                          const Domain& domain, double skin) {
  const std::size_t n = p.size();
  double r_max = 0.0, y_min = 1e300, y_max = -1e300;
  for (std::size_t i = 0; i < n; ++i) {
    if (!active[i]) continue;
    r_max = std::max(r_max, p.radius[i]);
    y_min = std::min(y_min, p.y[i]);
    y_max = std::max(y_max, p.y[i]);
  }
  offsets_.assign(n + 1, 0);
  neighbours_.clear();
  mirror_offsets_.assign(n + 1, 0);
  mirror_slots_.clear();
  mirror_positions_.clear();
  x0_ = p.x; y0_ = p.y; z0_ = p.z;
  half_skin_sq_ = 0.25 * skin * skin;
  if (y_min > y_max) return;

  // Cells at least as wide as the largest cut-off, 2 R_max + skin.
  const double cut = 2.0 * r_max + skin;
  const int ncx = std::max(1, static_cast<int>(domain.x_length / cut));
  const int ncz = std::max(1, static_cast<int>(domain.z_length / cut));
  const int ncy = std::max(1, static_cast<int>((y_max - y_min) / cut) + 1);
  const double hx = domain.x_length / ncx, hz = domain.z_length / ncz, hy = cut;
  if (ncx < 3 || ncz < 3)
    throw std::invalid_argument("periodic box too small for the neighbour search: need at least 3 cells of " +
                                std::to_string(cut) + " in x and z");
  const std::size_t ncells = static_cast<std::size_t>(ncx) * ncy * ncz;

  // Counting sort of the particles into cells (ascending index within a cell).
  particle_cell_.assign(n, -1);
  cell_start_.assign(ncells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!active[i]) continue;
    int cx = static_cast<int>(std::floor((domain.wrapX(p.x[i]) - domain.x_lo) / hx));
    int cz = static_cast<int>(std::floor((domain.wrapZ(p.z[i]) - domain.z_lo) / hz));
    int cy = static_cast<int>(std::floor((p.y[i] - y_min) / hy));
    cx = std::clamp(cx, 0, ncx - 1);
    cz = std::clamp(cz, 0, ncz - 1);
    cy = std::clamp(cy, 0, ncy - 1);
    const int c = (cy * ncz + cz) * ncx + cx;
    particle_cell_[i] = c;
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_particles_.assign(cell_start_[ncells], 0);
  {
    std::vector<std::int32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      if (particle_cell_[i] >= 0) cell_particles_[fill[particle_cell_[i]]++] = static_cast<std::int32_t>(i);
  }

  // Two passes over the 27 neighbouring cells: count, then fill, so the list is one
  // contiguous array in a fixed order whatever the thread count.
  auto visit = [&](std::size_t i, auto&& emit) {
    const int c = particle_cell_[i];
    const int cx = c % ncx, cz = (c / ncx) % ncz, cy = c / (ncx * ncz);
    for (int dy = -1; dy <= 1; ++dy) {
      const int yy = cy + dy;
      if (yy < 0 || yy >= ncy) continue;
      for (int dz = -1; dz <= 1; ++dz) {
        const int zz = (cz + dz + ncz) % ncz;
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = (cx + dx + ncx) % ncx;
          const int cell = (yy * ncz + zz) * ncx + xx;
          for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
            const std::int32_t j = cell_particles_[k];
            // owned by i: j of higher index, or fixed (i itself is mobile)
            if (static_cast<std::size_t>(j) <= i && !p.fixed[j]) continue;
            const double ddx = Domain::minimumImage(p.x[j] - p.x[i], domain.x_length);
            const double ddy = p.y[j] - p.y[i];
            const double ddz = Domain::minimumImage(p.z[j] - p.z[i], domain.z_length);
            const double rc = p.radius[i] + p.radius[j] + skin;
            if (ddx * ddx + ddy * ddy + ddz * ddz < rc * rc) emit(j);
          }
        }
      }
    }
  };

  std::vector<std::size_t> counts(n, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!active[i] || p.fixed[i]) continue;
    std::size_t count = 0;
    visit(i, [&](std::int32_t) { ++count; });
    counts[i] = count;
  }
  for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] = offsets_[i] + counts[i];
  neighbours_.resize(offsets_[n]);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!active[i] || p.fixed[i]) continue;
    std::size_t k = offsets_[i];
    visit(i, [&](std::int32_t j) { neighbours_[k++] = j; });
    // Ascending neighbour index: the summation order does not depend on cell layout.
    std::sort(neighbours_.begin() + static_cast<std::ptrdiff_t>(offsets_[i]),
              neighbours_.begin() + static_cast<std::ptrdiff_t>(offsets_[i + 1]));
  }

  // The mirror index, a counting sort of the slots by neighbour: ascending k per j.
  for (const std::int32_t j : neighbours_) ++mirror_offsets_[static_cast<std::size_t>(j) + 1];
  for (std::size_t j = 0; j < n; ++j) mirror_offsets_[j + 1] += mirror_offsets_[j];
  mirror_slots_.resize(neighbours_.size());
  std::vector<std::size_t> fill(mirror_offsets_.begin(), mirror_offsets_.end() - 1);
  mirror_positions_.resize(neighbours_.size());
  for (std::size_t k = 0; k < neighbours_.size(); ++k) {
    const std::size_t m = fill[static_cast<std::size_t>(neighbours_[k])]++;
    mirror_slots_[m] = static_cast<std::int32_t>(k);
    mirror_positions_[k] = static_cast<std::int32_t>(m);
  }
}

bool NeighbourList::needsRebuild(const Particles& p, const std::vector<std::uint8_t>& active) const {
  const std::size_t n = p.size();
  if (x0_.size() != n) return true;
  bool moved = false;
#pragma omp parallel for schedule(static) reduction(|| : moved)
  for (std::size_t i = 0; i < n; ++i) {
    if (!active[i] || p.fixed[i]) continue;
    const double dx = p.x[i] - x0_[i], dy = p.y[i] - y0_[i], dz = p.z[i] - z0_[i];
    if (dx * dx + dy * dy + dz * dz > half_skin_sq_) moved = true;
  }
  return moved;
}

}  // namespace dem
