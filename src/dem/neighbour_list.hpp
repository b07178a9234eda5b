// Half Verlet neighbour list built from a cell list (DESIGN Sec. 2, issue #7). Each
// pair appears once, in the list of its "owner" i: the mobile member of lower index,
// or the mobile member when the other is fixed. The force loop computes a pair once,
// adds it to i at once and leaves j's share in the pair's slot k; j gathers its slots
// (mirrorSlots) afterwards in ascending k. Both sums run in a fixed order: no atomics,
// bitwise the same for any thread count.
//
// A pair (i, j) is listed when |r_ij| < R_i + R_j + skin. The list stays valid while no
// particle has moved more than skin/2 since it was built.
#pragma once
#include <cstdint>
#include <vector>

#include "dem/domain.hpp"
#include "dem/particles.hpp"

namespace dem {

class NeighbourList {
 public:
  // Builds the list over the particles with active[i] != 0 (inactive ones, e.g.
  // parked after leaving through the outlet, are in no list). Fixed particles own
  // no pair (no force is computed on them) but are neighbours of mobile ones.
  void build(const Particles& p, const std::vector<std::uint8_t>& active, const Domain& domain,
             double skin);

  // Slots k in [begin(i), end(i)) hold the pairs owned by i, neighbour neighbours()[k],
  // in ascending neighbour index.
  std::size_t begin(std::size_t i) const { return offsets_[i]; }
  std::size_t end(std::size_t i) const { return offsets_[i + 1]; }
  const std::vector<std::int32_t>& neighbours() const { return neighbours_; }
  std::size_t pairCount() const { return neighbours_.size(); }

  // Slots mirrorSlots()[m], m in [mirrorBegin(j), mirrorEnd(j)), are the pairs in which
  // j is the neighbour, in ascending k.
  std::size_t mirrorBegin(std::size_t j) const { return mirror_offsets_[j]; }
  std::size_t mirrorEnd(std::size_t j) const { return mirror_offsets_[j + 1]; }
  const std::vector<std::int32_t>& mirrorSlots() const { return mirror_slots_; }
  // The inverse: slot k is entry mirrorPositions()[k] of the mirror index, so a share
  // written there is read back by j's gather in one sequential sweep.
  const std::vector<std::int32_t>& mirrorPositions() const { return mirror_positions_; }

  // True once some particle has moved more than skin/2 since build().
  bool needsRebuild(const Particles& p, const std::vector<std::uint8_t>& active) const;
  // The same test for one particle, for loops that move the particles anyway.
  bool movedTooFar(std::size_t i, double x, double y, double z) const {
    const double dx = x - x0_[i], dy = y - y0_[i], dz = z - z0_[i];
    return dx * dx + dy * dy + dz * dz > half_skin_sq_;
  }

 private:
  std::vector<std::size_t> offsets_;
  std::vector<std::int32_t> neighbours_;
  std::vector<std::size_t> mirror_offsets_;
  std::vector<std::int32_t> mirror_slots_;
  std::vector<std::int32_t> mirror_positions_;
  std::vector<double> x0_, y0_, z0_;  // positions at build time
  double half_skin_sq_ = 0.0;
  // cell list scratch
  std::vector<std::int32_t> cell_start_, cell_particles_, particle_cell_;
};

}  // namespace dem
