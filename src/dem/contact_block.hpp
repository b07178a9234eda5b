// The contact law (contact_law.hpp) over a block of touching pairs at once, as one
// vector loop: the pair loop's own gathers and scatters stay in passes around it, and
// the law's arithmetic (two sqrt, two divisions, ~90 flops) runs eight pairs to an
// AVX-512 instruction. The kinematics come in, and the results go out, as one line of
// eight lanes per pair (dem/lanes8.hpp), the form the gather and the scatter use; the
// law runs on one array per quantity, and two vectorised transposes join the two.
#pragma once
#include <cstddef>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/lanes8.hpp"

namespace dem {

struct ContactBlock {
  // in: r_j - r_i and its square; (v_i - v_j, R_i w_i + R_j w_j) per pair; R_i, R_j, gamma_n
  std::vector<double> dx, dy, dz, r2, ri, rj, gamma;
  std::vector<Lanes8> kinematics;
  // out: (the force on i, n_ij x f^t) per pair; the torques are R_i and R_j times the latter
  std::vector<Lanes8> result;
  // the law's own arrays: the kinematics and the results, one array per component
  std::vector<double> dvx, dvy, dvz, swx, swy, swz, fx, fy, fz, arm_x, arm_y, arm_z;
  std::size_t size = 0;  // pairs in use, at most the capacity

  // Room for n pairs in every array (size is left as it is).
  void reserve(std::size_t n) {
    if (dx.size() >= n) return;
    for (auto* v : {&dx, &dy, &dz, &r2, &ri, &rj, &gamma, &dvx, &dvy, &dvz, &swx, &swy, &swz, &fx, &fy, &fz, &arm_x,
                    &arm_y, &arm_z})
      v->resize(n);
    kinematics.resize(n);
    result.resize(n);
  }
};

// Fills the results of the block's first `size` pairs.
void applyContactLaw(const ContactCoefficients& k, ContactBlock& block);

}  // namespace dem
