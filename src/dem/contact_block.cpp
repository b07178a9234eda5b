#include "dem/contact_block.hpp"

#include <cmath>

namespace dem {

namespace {

// Raw pointers with no aliasing, so the compiler may vectorise the loops.

// The lines of eight lanes into one array per component (a transpose).
void splitKinematics(std::size_t n, const double* __restrict in, double* __restrict dvx, double* __restrict dvy,
                     double* __restrict dvz, double* __restrict swx, double* __restrict swy,
                     double* __restrict swz) {
  for (std::size_t h = 0; h < n; ++h) {
    const double* m = in + 8 * h;
    dvx[h] = m[0]; dvy[h] = m[1]; dvz[h] = m[2];
    swx[h] = m[4]; swy[h] = m[5]; swz[h] = m[6];
  }
}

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

// One array per component into lines of eight lanes (lanes 3 and 7: 0).
void joinResults(std::size_t n, const double* __restrict fx, const double* __restrict fy,
                 const double* __restrict fz, const double* __restrict arm_x, const double* __restrict arm_y,
                 const double* __restrict arm_z, double* __restrict out) {
  for (std::size_t h = 0; h < n; ++h) {
    double* m = out + 8 * h;
    m[0] = fx[h]; m[1] = fy[h]; m[2] = fz[h]; m[3] = 0.0;
    m[4] = arm_x[h]; m[5] = arm_y[h]; m[6] = arm_z[h]; m[7] = 0.0;
  }
}

}  // namespace

void applyContactLaw(const ContactCoefficients& k, ContactBlock& b) {
  splitKinematics(b.size, reinterpret_cast<const double*>(b.kinematics.data()), b.dvx.data(), b.dvy.data(), b.dvz.data(), b.swx.data(),
                  b.swy.data(), b.swz.data());
  lawLoop(k, b.size, b.dx.data(), b.dy.data(), b.dz.data(), b.r2.data(), b.dvx.data(), b.dvy.data(), b.dvz.data(),
          b.swx.data(), b.swy.data(), b.swz.data(), b.ri.data(), b.rj.data(), b.gamma.data(), b.fx.data(),
          b.fy.data(), b.fz.data(), b.arm_x.data(), b.arm_y.data(), b.arm_z.data());
  joinResults(b.size, b.fx.data(), b.fy.data(), b.fz.data(), b.arm_x.data(), b.arm_y.data(), b.arm_z.data(),
              reinterpret_cast<double*>(b.result.data()));
}

}  // namespace dem
