#include "dem/contact_block.hpp"

#include <cmath>

namespace dem {

namespace {

// Raw pointers with no aliasing, so the compiler may vectorise the loop.
void lawLoop(const ContactCoefficients k, std::size_t n, const double* __restrict dx, const double* __restrict dy,
             const double* __restrict dz, const double* __restrict r2, const double* __restrict dvx,
             const double* __restrict dvy, const double* __restrict dvz, const double* __restrict swx,
             const double* __restrict swy, const double* __restrict swz, const double* __restrict ri,
             const double* __restrict rj, const double* __restrict gamma, double* __restrict fx,
             double* __restrict fy, double* __restrict fz, double* __restrict arm_x, double* __restrict arm_y,
             double* __restrict arm_z) {
#pragma GCC ivdep
  for (std::size_t h = 0; h < n; ++h) {
    const double inv_r = 1.0 / std::sqrt(r2[h]);
    const Vec3 n_ij{dx[h] * inv_r, dy[h] * inv_r, dz[h] * inv_r};
    // c_ij = c_i - c_j + (R_i w_i + R_j w_j) x n_ij (contact_law.hpp)
    const Vec3 c_ij = Vec3{dvx[h], dvy[h], dvz[h]} + cross(Vec3{swx[h], swy[h], swz[h]}, n_ij);
    const PairForce pf = contactForce(k, n_ij, ri[h] + rj[h] - r2[h] * inv_r, c_ij, ri[h], rj[h], gamma[h]);
    fx[h] = pf.force_on_i.x; fy[h] = pf.force_on_i.y; fz[h] = pf.force_on_i.z;
    arm_x[h] = pf.arm.x; arm_y[h] = pf.arm.y; arm_z[h] = pf.arm.z;
  }
}

}  // namespace

void applyContactLaw(const ContactCoefficients& k, ContactBlock& b) {
  lawLoop(k, b.size, b.dx.data(), b.dy.data(), b.dz.data(), b.r2.data(), b.dvx.data(), b.dvy.data(), b.dvz.data(),
          b.swx.data(), b.swy.data(), b.swz.data(), b.ri.data(), b.rj.data(), b.gamma.data(), b.fx.data(),
          b.fy.data(), b.fz.data(), b.arm_x.data(), b.arm_y.data(), b.arm_z.data());
}

}  // namespace dem
