// The contact law (contact_law.hpp) over a block of touching pairs at once, as one
// vector loop, and the passes around it that move each pair's kinematics in from its
// two spheres and its results out to them. The law's arithmetic (two sqrt, two
// divisions, ~90 flops) runs as many pairs to an instruction as the path's vectors
// hold (eight on AVX-512) over one array per quantity; the spheres hold their motion
// (v, w) and load (f, T) as one line each (dem/lanes8.hpp). The gather and the
// scatter turn pairs' lines into the arrays' vectors, and back, by transposes in
// registers. Each function runs the path chosen at run time (dem/simd_path.hpp).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/lanes8.hpp"

namespace dem {

struct ContactBlock {
  // in: r_j - r_i and its square, v_i - v_j, R_i w_i + R_j w_j, R_i, R_j, gamma_n
  std::vector<double> dx, dy, dz, r2, dvx, dvy, dvz, swx, swy, swz, ri, rj, gamma;
  // out: the force on i and n_ij x f^t (the torques are R_i and R_j times it)
  std::vector<double> fx, fy, fz, arm_x, arm_y, arm_z;
  std::size_t size = 0;  // pairs in use, at most the capacity

  // Room for n pairs in every array (size is left as it is).
  void reserve(std::size_t n) {
    if (dx.size() >= n) return;
    for (auto* v : {&dx, &dy, &dz, &r2, &dvx, &dvy, &dvz, &swx, &swy, &swz, &ri, &rj, &gamma, &fx, &fy, &fz, &arm_x,
                    &arm_y, &arm_z})
      v->resize(n);
  }
};

// The pairs of a block as the force pass holds them: pair h joins spheres
// i = first[slot[h]] and j = second[slot[h]], of damping gamma_n = gamma[slot[h]].
struct BlockPairs {
  const std::uint32_t* slot;
  const std::int32_t *first, *second;
  const double* gamma;
};

// The kinematics of the block's first `size` pairs, their radii and gamma_n.
void gatherKinematics(const BlockPairs& pairs, const double* radius, const Lanes8* motion, ContactBlock& block);

// Fills the outputs of the block's first `size` pairs.
void applyContactLaw(const ContactCoefficients& k, ContactBlock& block);

// Adds each pair's results to its two spheres: f and R_i n_ij x f^t to i, -f and
// R_j n_ij x f^t to j (not to a fixed j: the base holds still).
void scatterResults(const BlockPairs& pairs, const std::uint8_t* fixed, const ContactBlock& block, Lanes8* load);

}  // namespace dem
