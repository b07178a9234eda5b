// The force pass's distance tests (src/dem/README.md): which of a block's pairs touch,
// compacted into a ContactBlock with r_j - r_i at the nearest periodic image (x and z),
// its square, and each touching pair's place among the near pairs. Branch-free; each
// function runs the path chosen at run time (dem/simd_path.hpp). The refresh and the
// near pairs' test compute the separation alike: the same bits either way.
#pragma once
#include <cstddef>
#include <cstdint>

#include "dem/centre.hpp"
#include "dem/contact_block.hpp"

namespace dem {

// Sphere centres and radii as lines (dem/centre.hpp), and the periods in x and z.
struct PairPositions {
  const Centre* centre;
  double x_length, z_length;
};

// The near pairs [b, e), pair h joining first[h] and second[h]: the touching ones into
// block (from 0) and their h into slot; returns how many (block.size is left as it is).
std::size_t touchingNearPairs(const PairPositions& s, const std::int32_t* first, const std::int32_t* second,
                              std::size_t b, std::size_t e, ContactBlock& block, std::uint32_t* slot);

// The near pairs of the listed pairs [b, e) (owner own[k], neighbour nb[k], damping
// gamma[k]), those whose gap is below near_gap, kept in place from b on in near_first,
// near_second, near_gamma; the touching ones into block and their near place into slot.
struct RefreshedPairs {
  std::size_t near_end;  // the near pairs are [b, near_end)
  std::size_t touching;
};
RefreshedPairs refreshNearPairs(const PairPositions& s, const std::int32_t* own, const std::int32_t* nb,
                                const double* gamma, double near_gap, std::size_t b, std::size_t e,
                                std::int32_t* near_first, std::int32_t* near_second, double* near_gamma,
                                ContactBlock& block, std::uint32_t* slot);

}  // namespace dem
