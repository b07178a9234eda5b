// Particles re-ordered by position at each neighbour-list rebuild: sorted by
// the cell of a grid of spacing ~ the list's cut-off, y slowest, x fastest, so that
// particles near in space are near in memory and the pair loop reads neighbours from
// cache. A stable counting sort: an ordered array stays as it is (a state taken right
// after a rebuild resumes in the same order); inactive particles go last. Particles::id
// stays the stable identity of each particle.
#pragma once
#include <cstdint>
#include <vector>

#include "dem/domain.hpp"
#include "dem/particles.hpp"

namespace dem {

// order[new_index] = old_index.
std::vector<std::size_t> spatialOrder(const Particles& p, const std::vector<std::uint8_t>& active, const Domain& domain,
                                      double cell_size);

// Applies `order` to every per-particle array and to the active flags.
void reorder(const std::vector<std::size_t>& order, Particles& p, std::vector<std::uint8_t>& active);

}  // namespace dem
