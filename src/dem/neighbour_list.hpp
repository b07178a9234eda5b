// Half Verlet neighbour list built from a cell list (src/dem/README.md). Each
// pair appears once, in the list of its "owner" i: the mobile member of lower index,
// or the mobile member when the other is fixed. The force loop computes a pair once
// and adds it to both spheres at once.
//
// The owners are cut into chunks, contiguous index ranges, such that every mobile
// neighbour of an owner in chunk c lies in chunk c or c + 1. Owners of even chunks then
// never write to the same sphere as each other, nor do those of odd chunks: the force
// loop runs the even chunks in parallel, and odd chunk c once even chunks c - 1 and
// c + 1 are done (ChunkSchedule), with no atomics in the loop, and each sphere's sum
// runs in an order fixed by the chunks alone, bitwise the same for any thread count.
// The chunks follow from the list itself (no assumption on the spatial order), about
// one layer of particles each when the particles are sorted by height.
//
// A pair (i, j) is listed when |r_ij| < R_i + R_j + skin. The list stays valid while no
// particle has moved more than skin/2 since it was built (Simulation bounds that by the
// summed largest speed).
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
  // owners()[k] = i for k in [begin(i), end(i)): a loop may run over the slots of many
  // owners at once, with no inner loop of a few iterations to mispredict.
  const std::vector<std::int32_t>& owners() const { return owners_; }
  // Owned pairs of i in contact when the list was built: the force pass's work, to
  // share it among threads.
  std::size_t touchingAtBuild(std::size_t i) const { return static_cast<std::size_t>(touching_[i]); }
  std::size_t pairCount() const { return neighbours_.size(); }

  // Chunk c holds the particles [chunkBegin(c), chunkBegin(c + 1)); there are at least
  // two (some may be empty) and they cover all particles.
  std::size_t chunkCount() const { return chunk_begin_.size() - 1; }
  std::size_t chunkBegin(std::size_t c) const { return chunk_begin_[c]; }

 private:
  void buildChunks(const Particles& p);

  std::vector<std::size_t> offsets_;
  std::vector<std::int32_t> neighbours_;
  std::vector<std::int32_t> owners_;
  std::vector<std::int32_t> touching_;
  std::vector<std::size_t> chunk_begin_;
  // cell list scratch
  std::vector<std::int32_t> cell_start_, cell_particles_, particle_cell_, row_scratch_;
  std::vector<std::uint8_t> cell_fixed_;  // per cell: holds a fixed particle
};

}  // namespace dem
