// One contact as the coarse-graining sees it (paper Sec. II, Eq. for sigma_c):
// the force on particle i from j (or from a wall), the branch vector r_i - r_j
// (for a wall: r_i - contact point on the wall), and the contact point
// r_c = r_j + R_j n with n = (r_i - r_j)/|r_i - r_j| (for a wall: the wall point).
// Each pair appears once; wall and bumpy-base contacts are included.
#pragma once
#include <vector>

#include "dem/vec3.hpp"

namespace dem {

struct ContactSample {
  Vec3 point;       // r_c, where the contact is binned
  Vec3 force_on_i;  // f_ij
  Vec3 branch;      // r_i - r_j
};

using ContactList = std::vector<ContactSample>;

}  // namespace dem
