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
  owners_.clear();
  touching_.assign(n, 0);
  if (y_min > y_max) {
    buildChunks(p);
    return;
  }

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

  std::vector<double> xw(n), zw(n);  // wrapped into the box: cells and images use these
  for (std::size_t i = 0; i < n; ++i) {
    xw[i] = domain.wrapX(p.x[i]);
    zw[i] = domain.wrapZ(p.z[i]);
  }
  // Counting sort of the particles into cells (ascending index within a cell).
  particle_cell_.assign(n, -1);
  cell_start_.assign(ncells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!active[i]) continue;
    int cx = static_cast<int>(std::floor((xw[i] - domain.x_lo) / hx));
    int cz = static_cast<int>(std::floor((zw[i] - domain.z_lo) / hz));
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
  cell_fixed_.assign(ncells, 0);  // cells holding a fixed particle, a candidate of any index
  for (std::size_t i = 0; i < n; ++i)
    if (particle_cell_[i] >= 0 && p.fixed[i]) cell_fixed_[particle_cell_[i]] = 1;

  // Per cell, the particles of its 27 neighbouring cells are copied once into a
  // candidate buffer, shifted to the periodic image next to the cell, and each
  // particle of the cell then tests them all in one flat, branch-free vector loop (a
  // loop per neighbouring cell would end in a mispredicted branch every two or three
  // particles) and compacts the listed ones in a second loop (the compaction's stores
  // depend on the count, which keeps the test from vectorising: together 12 % faster
  // than one loop, the same list). The copy takes the three cells of an x row as one
  // run of the sorted particles (nine runs, not 27 short loops that each end in a
  // mispredicted branch) and skips whole a run that can add no candidate. Its
  // neighbours go to a scratch row of `row` slots (a dense packing has about 6 owned
  // pairs within the cut-off); if one has more, the search runs again with longer rows.
  std::vector<std::size_t> counts(n, 0);
  std::size_t row = 32, stride = 0, longest = 0;
  for (;;) {
    stride = row + 1;  // one spare slot for the writes of candidates that miss
    row_scratch_.resize(n * stride);
    longest = 0;
#pragma omp parallel reduction(max : longest)
    {
      // The candidates, an array per field so that the test below is one vector loop:
      // image position, R_j + skin, index, whether fixed (owned by any mobile
      // neighbour, whatever the index); and the test's verdict per candidate.
      std::vector<double> cand_x, cand_y, cand_z, cand_reach;
      std::vector<std::int32_t> cand_j, cand_fixed, cand_listed;
#pragma omp for schedule(static)
      for (std::size_t c = 0; c < ncells; ++c) {
        if (cell_start_[c] == cell_start_[c + 1]) continue;
        const int cx = static_cast<int>(c % ncx), cz = static_cast<int>((c / ncx) % ncz),
                  cy = static_cast<int>(c / (static_cast<std::size_t>(ncx) * ncz));
        // A mobile candidate of lower index than all of the cell's particles is owned by
        // none of them: dropped (with the spatial order, about half of the 27 cells).
        // Written always and kept or not by the count: no branch per candidate.
        const std::int32_t lowest = cell_particles_[cell_start_[c]];
        std::size_t nc = 0;
        // the particles of cells [first, last) of one x row, shifted by (sx, sz)
        auto take = [&](int first, int last, double sx, double sz) {
          const int b = cell_start_[first], e = cell_start_[last];
          // a run with no fixed particle and all below the cell's lowest adds nothing
          bool keep = false;
          for (int cell = first; cell < last; ++cell)
            keep |= cell_fixed_[cell] != 0 ||
                    (cell_start_[cell + 1] > cell_start_[cell] && cell_particles_[cell_start_[cell + 1] - 1] >= lowest);
          if (!keep) return;
          if (cand_j.size() < nc + static_cast<std::size_t>(e - b)) {
            const std::size_t room = 2 * (nc + e - b);
            for (auto* v : {&cand_x, &cand_y, &cand_z, &cand_reach}) v->resize(room);
            for (auto* v : {&cand_j, &cand_fixed, &cand_listed}) v->resize(room);
          }
          for (int k = b; k < e; ++k) {
            const std::int32_t j = cell_particles_[k];
            const std::int32_t fixed = p.fixed[j] ? 1 : 0;
            cand_x[nc] = xw[j] + sx; cand_y[nc] = p.y[j]; cand_z[nc] = zw[j] + sz;
            cand_reach[nc] = p.radius[j] + skin;
            cand_j[nc] = j; cand_fixed[nc] = fixed;
            nc += (j >= lowest) | fixed;
          }
        };
        for (int dy = -1; dy <= 1; ++dy) {
          const int yy = cy + dy;
          if (yy < 0 || yy >= ncy) continue;
          for (int dz = -1; dz <= 1; ++dz) {
            // the neighbouring x row and the shift to its periodic image (no division)
            const int zz = cz + dz < 0 ? cz + dz + ncz : cz + dz >= ncz ? cz + dz - ncz : cz + dz;
            const double sz = cz + dz < 0 ? -domain.z_length : cz + dz >= ncz ? domain.z_length : 0.0;
            const int xrow = (yy * ncz + zz) * ncx;
            // cells cx - 1 .. cx + 1 are one run of the sorted particles, but at the
            // periodic ends (ncx >= 3), in the same order as dx = -1, 0, 1
            if (cx == 0) {
              take(xrow + ncx - 1, xrow + ncx, -domain.x_length, sz);
              take(xrow, xrow + 2, 0.0, sz);
            } else if (cx == ncx - 1) {
              take(xrow + cx - 1, xrow + cx + 1, 0.0, sz);
              take(xrow, xrow + 1, domain.x_length, sz);
            } else {
              take(xrow + cx - 1, xrow + cx + 2, 0.0, sz);
            }
          }
        }
        for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          const std::size_t i = static_cast<std::size_t>(cell_particles_[k]);
          if (p.fixed[i]) continue;  // fixed particles own no pair
          const double xi = xw[i], yi = p.y[i], zi = zw[i], Ri = p.radius[i];
          std::int32_t* out = row_scratch_.data() + i * stride;
          // The test as one vector loop over the candidates, then their compaction.
          // (Plain local pointers and bounds: with the captured nc and skin the
          // compiler must assume that the verdicts' stores change them.)
          const double *qx = cand_x.data(), *qy = cand_y.data(), *qz = cand_z.data(), *qr = cand_reach.data();
          const std::int32_t *qj = cand_j.data(), *qa = cand_fixed.data();
          std::int32_t* keep = cand_listed.data();
          const double sk = skin;
          const std::int32_t self = static_cast<std::int32_t>(i);
          std::int32_t touching = 0;
          const std::size_t m = nc;
          for (std::size_t h = 0; h < m; ++h) {
            const double ddx = qx[h] - xi, ddy = qy[h] - yi, ddz = qz[h] - zi;
            const double rc = Ri + qr[h];
            // owned by i: j of higher index, or fixed (i itself is mobile)
            const bool owned = (qj[h] > self) | (qa[h] != 0);
            const double r2 = ddx * ddx + ddy * ddy + ddz * ddz;
            const bool near = r2 < rc * rc;
            const bool touch = r2 < (rc - sk) * (rc - sk);
            keep[h] = owned & near;
            touching += owned & touch;
          }
          std::size_t count = 0;
          for (std::size_t h = 0; h < m; ++h) {
            out[std::min(count, row)] = qj[h];
            count += keep[h];
          }
          counts[i] = count;
          touching_[i] = static_cast<std::int32_t>(touching);
          longest = std::max(longest, count);
        }
      }
    }
    if (longest <= row) break;
    row = longest;
  }
  for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] = offsets_[i] + counts[i];
  neighbours_.resize(offsets_[n]);
  owners_.resize(offsets_[n]);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    std::int32_t* out = neighbours_.data() + offsets_[i];
    const std::size_t count = counts[i];
    std::copy_n(row_scratch_.data() + i * stride, count, out);
    // Ascending neighbour index, so the summation order does not depend on the cell
    // layout: an insertion sort, as the rows are short.
    for (std::size_t a = 1; a < count; ++a) {
      const std::int32_t v = out[a];
      std::size_t b = a;
      for (; b > 0 && out[b - 1] > v; --b) out[b] = out[b - 1];
      out[b] = v;
    }
    std::fill_n(owners_.data() + offsets_[i], count, static_cast<std::int32_t>(i));
  }

  buildChunks(p);
}

// Greedy, smallest chunks first: chunk c + 2 starts past the farthest mobile neighbour
// of chunk c (and past chunk c + 1), so chunk c's writes stay in chunks c and c + 1.
void NeighbourList::buildChunks(const Particles& p) {
  const std::size_t n = p.size();
  auto reach = [&](std::size_t lo, std::size_t hi) {  // farthest particle [lo, hi) writes to
    std::size_t far = hi == lo ? lo : hi - 1;
    for (std::size_t k = offsets_[lo]; k < offsets_[hi]; ++k) {
      const std::size_t j = static_cast<std::size_t>(neighbours_[k]);
      if (!p.fixed[j]) far = std::max(far, j);  // fixed neighbours receive nothing
    }
    return far;
  };
  chunk_begin_.assign(1, 0);
  if (n > 0) chunk_begin_.push_back(std::min(n, reach(0, 1) + 1));
  while (chunk_begin_.back() < n) {
    const std::size_t c = chunk_begin_.size() - 2;  // the chunk before the one being closed
    const std::size_t next = std::max(chunk_begin_.back() + 1, reach(chunk_begin_[c], chunk_begin_[c + 1]) + 1);
    chunk_begin_.push_back(std::min(n, next));
  }
  while (chunk_begin_.size() < 3) chunk_begin_.push_back(n);
}

}  // namespace dem
