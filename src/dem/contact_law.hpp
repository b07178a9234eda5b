// Contact law of the paper (Sec. II, Eqs. for f^n_ij, f^t_ij and the Coulomb cap),
// with doc/DESIGN.md typo 1 corrected (the normal part of c is (c.n)n):
//
//   n_ij  = (r_j - r_i)/|r_j - r_i|,        delta = R_i + R_j - |r_j - r_i|
//   c_ij  = c_i - c_j + (R_i w_i + R_j w_j) x n_ij
//   c^n   = (c_ij . n_ij) n_ij,             c^t = c_ij - c^n
//   f^n   = -k_n delta n_ij - gamma_n c^n
//   f^t   = -min(mu_p |f^n|, gamma_t |c^t|) t_ij,   t_ij = c^t/|c^t|
//   torque on i: R_i n_ij x f^t
//
// No tangential spring (k_t = 0), hence no contact history. Walls use the same
// law with R_j = 0, zero wall velocity and m_eff = m_i.
#pragma once
#include <cmath>

#include "dem/vec3.hpp"

namespace dem {

enum class DampingModel {
  PerPair,   // gamma_n from each pair's effective mass: e is the same for every pair
  MeanPair,  // one gamma_n, that of two spheres of the mean diameter
};

struct ContactParameters {
  double stiffness = 1e6;               // k_n
  double restitution = 0.9;             // e_p
  double friction = 0.4;                // mu_p
  double tangential_damping_ratio = 1;  // gamma_t / gamma_n (the paper: 1)
  DampingModel damping_model = DampingModel::PerPair;
  double mean_pair_mass = 0.0;          // m_eff used by MeanPair (set by the system)
};

// Damping ratio of a linear spring-dashpot with restitution e:
// zeta = -ln e / sqrt(pi^2 + ln^2 e).
inline double dampingRatioForRestitution(double restitution) {
  const double l = std::log(restitution);
  return -l / std::sqrt(M_PI * M_PI + l * l);
}

// gamma_n = 2 zeta sqrt(k_n m_eff) gives restitution e for a pair of effective mass m_eff.
inline double dampingForRestitution(double restitution, double effective_mass, double stiffness) {
  return 2.0 * dampingRatioForRestitution(restitution) * std::sqrt(stiffness * effective_mass);
}

// Duration of a binary collision of the linear spring-dashpot:
// t_c = pi / sqrt(k/m_eff - (gamma/(2 m_eff))^2).
inline double contactDuration(const ContactParameters& p, double effective_mass) {
  const double gamma = dampingForRestitution(p.restitution, effective_mass, p.stiffness);
  const double w2 = p.stiffness / effective_mass - std::pow(gamma / (2.0 * effective_mass), 2);
  return M_PI / std::sqrt(w2);
}

// Precomputed per-system constants so the pair kernel does no transcendental work
// beyond one sqrt.
struct ContactCoefficients {
  double stiffness;
  double friction;
  double tangential_damping_ratio;
  double two_zeta_sqrt_k;  // gamma_n = two_zeta_sqrt_k * sqrt(m_eff)
  double fixed_gamma_n;    // > 0 for DampingModel::MeanPair
};

inline ContactCoefficients makeCoefficients(const ContactParameters& p) {
  ContactCoefficients c;
  c.stiffness = p.stiffness;
  c.friction = p.friction;
  c.tangential_damping_ratio = p.tangential_damping_ratio;
  c.two_zeta_sqrt_k = 2.0 * dampingRatioForRestitution(p.restitution) * std::sqrt(p.stiffness);
  c.fixed_gamma_n = p.damping_model == DampingModel::MeanPair
                        ? dampingForRestitution(p.restitution, p.mean_pair_mass, p.stiffness)
                        : 0.0;
  return c;
}

inline Vec3 contactVelocity(Vec3 v_i, Vec3 v_j, Vec3 w_i, Vec3 w_j, double R_i, double R_j, Vec3 n_ij) {
  return v_i - v_j + cross(R_i * w_i + R_j * w_j, n_ij);
}

// gamma_n of a pair with inv_mass_sum = 1/m_i + 1/m_j (1/m_i for a wall or a fixed
// particle): it depends on the pair only, so the loop may compute it once per list build.
inline double normalDamping(const ContactCoefficients& k, double inv_mass_sum) {
  return k.fixed_gamma_n > 0.0 ? k.fixed_gamma_n : k.two_zeta_sqrt_k * std::sqrt(1.0 / inv_mass_sum);
}

struct PairForce {
  Vec3 force_on_i;   // f^n + f^t; the force on j is its opposite
  Vec3 torque_on_i;  // R_i n_ij x f^t
  Vec3 torque_on_j;  // R_j n_ij x f^t: n_ji = -n_ij and f^t_ji = -f^t_ij
  Vec3 arm;          // n_ij x f^t: the torques are R_i arm and R_j arm
};

// The pure pair kernel: geometry and kinematics in, forces and torques out.
// f^n is along n_ij, so |f^n| = |k_n delta + gamma_n c.n| needs no sqrt; below the
// Coulomb cap f^t = -gamma_t c^t needs none either (compare the squares).
inline PairForce contactForce(const ContactCoefficients& k, Vec3 n_ij, double overlap, Vec3 c_ij, double R_i,
                              double R_j, double gamma_n) {
  const double cn = dot(c_ij, n_ij);
  const Vec3 c_t = c_ij - cn * n_ij;
  const double fn = -k.stiffness * overlap - gamma_n * cn;  // f^n = fn n_ij
  const double gamma_t = k.tangential_damping_ratio * gamma_n;
  const double cap = k.friction * std::fabs(fn);  // mu_p |f^n|
  const double ct2 = dot(c_t, c_t);
  // f^t = -(|f^t| / |c^t|) c^t
  const double ratio = gamma_t * gamma_t * ct2 <= cap * cap ? gamma_t : cap / std::sqrt(ct2);
  const Vec3 f_t = -ratio * c_t;
  const Vec3 arm = cross(n_ij, f_t);
  return PairForce{fn * n_ij + f_t, R_i * arm, R_j * arm, arm};
}

}  // namespace dem
