// Verlet neighbour list built from a cell list (DESIGN Sec. 2, issue: speed from the
// first line). The list is "full": each pair appears in the lists of both particles,
// so the force on a particle is summed by that particle alone, in list order, with
// no atomics and bitwise the same for any thread count.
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
  // parked after leaving through the outlet, are in no list). Fixed particles get
  // no list of their own (no force is computed on them) but are neighbours of others.
  void build(const Particles& p, const std::vector<std::uint8_t>& active, const Domain& domain,
             double skin);

  std::size_t begin(std::size_t i) const { return offsets_[i]; }
  std::size_t end(std::size_t i) const { return offsets_[i + 1]; }
  const std::vector<std::int32_t>& neighbours() const { return neighbours_; }
  std::size_t pairCount() const { return neighbours_.size(); }

  // True once some particle has moved more than skin/2 since build().
  bool needsRebuild(const Particles& p, const std::vector<std::uint8_t>& active) const;

 private:
  std::vector<std::size_t> offsets_;
  std::vector<std::int32_t> neighbours_;
  std::vector<double> x0_, y0_, z0_;  // positions at build time
  double half_skin_sq_ = 0.0;
  // cell list scratch
  std::vector<std::int32_t> cell_start_, cell_particles_, particle_cell_;
};

}  // namespace dem
