// The contact law (contact_law.hpp) over a block of touching pairs at once, one array
// per quantity, as one vector loop: the pair loop's own gathers and scatters stay in
// scalar passes around it, and the law's arithmetic (two sqrt, two divisions, ~90
// flops) runs eight pairs to an AVX-512 instruction.
#pragma once
#include <cstddef>
#include <vector>

#include "dem/contact_law.hpp"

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

// Fills the outputs of the block's first `size` pairs.
void applyContactLaw(const ContactCoefficients& k, ContactBlock& block);

}  // namespace dem
