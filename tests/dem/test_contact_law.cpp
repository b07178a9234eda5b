// The contact law alone and in binary collisions (doc/DESIGN.md Sec. 2): restitution,
// friction cap, Newton's third law, rolling without slipping.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "dem/contact_law.hpp"
#include "dem/simulation.hpp"

using namespace dem;

namespace {

SystemSpec emptySpace(double dt) {
  SystemSpec s;
  s.domain = Domain{0.0, 20.0, 0.0, 20.0};
  s.gravity = {0.0, 0.0, 0.0};
  s.dt = dt;
  return s;
}

// Head-on collision of two spheres of diameters d1, d2 approaching at relative speed 1.
double measuredRestitution(double d1, double d2, double dt) {
  Particles p;
  p.add({8.0, 5.0, 10.0}, d1, 1.0);
  p.add({8.0 + 0.5 * (d1 + d2) + 0.01, 5.0, 10.0}, d2, 1.0);
  p.vx[0] = 0.5;
  p.vx[1] = -0.5;
  Simulation sim(emptySpace(dt), p);
  const double before = sim.particles().vx[0] - sim.particles().vx[1];
  // the collision lasts ~1.6e-3; run well past it
  sim.advance(static_cast<long>(0.03 / dt));
  const double after = sim.particles().vx[0] - sim.particles().vx[1];
  return -after / before;
}

// A sphere of diameter 1 with its centre at `height` above a closed flat base at y = 0,
// falling onto it at speed 1, no gravity.
Simulation sphereFallingOnBase(double dt, double height) {
  SystemSpec s = emptySpace(dt);
  s.base = FlatBase{0.0, 0.0, 0.0};
  Particles p;
  p.add({5.0, height, 5.0}, 1.0, 1.0);
  p.vy[0] = -1.0;
  return Simulation(s, p);
}

}  // namespace

TEST(ContactLaw, DampingForRestitutionMatchesTheDesignValue) {
  // m_eff of two d = 1 spheres = (pi/6)/2; doc/DESIGN.md Sec. 2 quotes gamma_n ~ 34.3
  EXPECT_NEAR(dampingForRestitution(0.9, M_PI / 12.0, 1e6), 34.3, 0.05);
  EXPECT_DOUBLE_EQ(dampingForRestitution(1.0, 1.0, 1e6), 0.0);  // e = 1: no damping
}

TEST(ContactLaw, HeadOnParticleParticleRestitutionAtSmallStep) {
  for (double d2 : {0.9, 1.0, 1.1}) {
    SCOPED_TRACE(d2);
    EXPECT_NEAR(measuredRestitution(1.0, d2, 1e-6), 0.9, 1e-3);
  }
}

// Two spheres start 1.1 apart, beyond the list's skin of 0.2, and close at 5: the list
// must expire (by the bound on how far any sphere can have moved) and list the pair
// before they touch. Were the bound half as safe, the rebuilds would find them 0.3 apart
// (not listed), then overlapping by 0.1: the collision would explode.
TEST(ContactLaw, PairApproachingFromBeyondTheSkinIsSeenInTime) {
  const double dt = 1e-4;
  SystemSpec s = emptySpace(dt);
  ASSERT_DOUBLE_EQ(s.skin, 0.2);
  Particles p;
  p.add({8.0, 5.0, 10.0}, 1.0, 1.0);
  p.add({8.0 + 1.0 + 1.1, 5.0, 10.0}, 1.0, 1.0);
  p.vx[0] = 2.5;
  p.vx[1] = -2.5;
  Simulation sim(s, p);
  double max_overlap = 0.0;
  for (int k = 0; k < 4000; ++k) {
    sim.step();
    const double gap = sim.particles().x[1] - sim.particles().x[0] - 1.0;
    max_overlap = std::max(max_overlap, -gap);
  }
  EXPECT_GT(sim.rebuildCount(), 4) << "the list expired on the way";
  // the linear spring's largest overlap: v_rel sqrt(m_eff / k) = 5 sqrt(0.26e-6) ~ 2.5e-3
  EXPECT_LT(max_overlap, 3e-3);
  EXPECT_NEAR(-(sim.particles().vx[0] - sim.particles().vx[1]) / 5.0, 0.9, 0.01);
}

TEST(ContactLaw, HeadOnParticleWallRestitutionAtSmallStep) {
  Simulation sim = sphereFallingOnBase(1e-6, 0.51);
  sim.advance(30000);
  EXPECT_NEAR(sim.particles().vy[0] / 1.0, 0.9, 1e-3);  // e = v_out / v_in
  EXPECT_NEAR(sim.particles().vx[0], 0.0, 1e-12);         // head-on: no tangential motion
}

// The force pass tests a chunk's spheres against the base only when its lowest centre
// is within the largest radius of it; that lowest must follow every drift, not only
// the rebuilds. A sphere stepped one step at a time (each step's drift outside the
// force pass) reaches the base 0.09 below where the list's build saw it, before the
// list expires: it must bounce there, with its restitution, not sink into the base.
TEST(ContactLaw, SphereSteppedSinglyMeetsTheBaseBeforeTheListExpires) {
  Simulation sim = sphereFallingOnBase(1e-5, 0.59);
  const long rebuilds = sim.rebuildCount();
  double lowest = 1.0;
  long rebuilds_at_contact = -1;
  for (int k = 0; k < 12000; ++k) {  // contact at t = 0.09, over by t ~ 0.0923
    sim.step();
    if (rebuilds_at_contact < 0 && sim.particles().y[0] < 0.5) rebuilds_at_contact = sim.rebuildCount();
    lowest = std::min(lowest, sim.particles().y[0]);
  }
  ASSERT_GE(rebuilds_at_contact, 0) << "the sphere never reached the base";
  EXPECT_EQ(rebuilds_at_contact, rebuilds) << "the list was rebuilt before the contact: the case is not tested";
  // the linear spring's largest overlap: v sqrt(m / k) = sqrt(0.52e-6) ~ 7.2e-4
  EXPECT_GT(lowest, 0.5 - 1e-3);
  EXPECT_NEAR(sim.particles().vy[0], 0.9, 1e-2);
}

TEST(ContactLaw, FrictionIsCappedByCoulomb) {
  ContactParameters p;
  const ContactCoefficients k = makeCoefficients(p);
  const Vec3 n{0.0, 1.0, 0.0};
  // fast sliding: gamma_t |c_t| >> mu |f_n|, so |f_t| = mu |f_n|
  const PairForce fast = contactForce(k, n, 1e-4, {100.0, 0.0, 0.0}, 0.5, 0.5, normalDamping(k, 2.0 / (M_PI / 6.0)));
  const double fn = std::fabs(fast.force_on_i.y);
  EXPECT_NEAR(std::fabs(fast.force_on_i.x), 0.4 * fn, 1e-12 * fn);  // mu_p = 0.4
  EXPECT_LT(fast.force_on_i.x, 0.0);  // opposes the sliding
  // slow sliding: the dashpot is below the cap, |f_t| = gamma_t |c_t|
  const double gamma = dampingForRestitution(0.9, M_PI / 12.0, 1e6);
  const PairForce slow = contactForce(k, n, 1e-4, {1e-3, 0.0, 0.0}, 0.5, 0.5, normalDamping(k, 2.0 / (M_PI / 6.0)));
  EXPECT_NEAR(slow.force_on_i.x, -gamma * 1e-3, 1e-9);
}

TEST(ContactLaw, NewtonsThirdLawForTheSwappedPair) {
  const ContactCoefficients k = makeCoefficients(ContactParameters{});
  const Vec3 vi{0.3, -0.2, 0.1}, vj{-0.1, 0.4, 0.2}, wi{1.0, 2.0, -1.0}, wj{-0.5, 0.3, 0.7};
  const double Ri = 0.45, Rj = 0.55;
  const Vec3 n{0.6, 0.8, 0.0};
  const Vec3 cij = contactVelocity(vi, vj, wi, wj, Ri, Rj, n);
  const Vec3 cji = contactVelocity(vj, vi, wj, wi, Rj, Ri, -n);
  const double ims = 1.0 / 0.3 + 1.0 / 0.7;
  const PairForce fij = contactForce(k, n, 1e-3, cij, Ri, Rj, normalDamping(k, ims));
  const PairForce fji = contactForce(k, -n, 1e-3, cji, Rj, Ri, normalDamping(k, ims));
  EXPECT_DOUBLE_EQ(fij.force_on_i.x, -fji.force_on_i.x);
  EXPECT_DOUBLE_EQ(fij.force_on_i.y, -fji.force_on_i.y);
  EXPECT_DOUBLE_EQ(fij.force_on_i.z, -fji.force_on_i.z);
  // torques R_i n x f_t and R_j n x f_t: same direction, in ratio R_i/R_j
  EXPECT_NEAR(fij.torque_on_i.x * Rj, fji.torque_on_i.x * Ri, 1e-12);
  EXPECT_NEAR(fij.torque_on_i.z * Rj, fji.torque_on_i.z * Ri, 1e-12);
  // the torque on j reported by the (i, j) call is the swapped call's torque on i
  EXPECT_NEAR(fij.torque_on_j.x, fji.torque_on_i.x, 1e-12);
  EXPECT_NEAR(fij.torque_on_j.y, fji.torque_on_i.y, 1e-12);
  EXPECT_NEAR(fij.torque_on_j.z, fji.torque_on_i.z, 1e-12);
}

TEST(ContactLaw, SlidingSphereEndsRollingAtFiveSeventhsOfItsSpeed) {
  SystemSpec s = emptySpace(1e-4);
  s.gravity = {0.0, -1.0, 0.0};
  s.base = FlatBase{0.0, 0.0, 0.0};
  Particles p;
  p.add({5.0, 0.5 - (M_PI / 6.0) / 1e6, 5.0}, 1.0, 1.0);  // resting overlap m g / k_n
  p.vx[0] = 1.0;
  Simulation sim(s, p);
  // sliding stops after t = 2 v0 / (7 mu g) = 0.71; run to t = 3
  sim.advance(30000);
  // v = v0 - mu g t and w R = (5/2) mu g t meet at v = 5/7 v0 (I = 2/5 m R^2)
  EXPECT_NEAR(sim.particles().vx[0], 5.0 / 7.0, 2e-3);
  EXPECT_NEAR(-sim.particles().wz[0] * 0.5, sim.particles().vx[0], 2e-3);  // rolling: v = -w_z R
}

// The block form (dem/contact_block.hpp) gives each pair what the scalar law gives it,
// gathered from and scattered to its spheres' lines: 21 pairs, two full groups of eight
// for the vector transposes and a remainder of five, sliding and sticking, every
// component distinct so that a lane mixed up in the transposes shows; the last pair's
// second sphere is fixed and gets nothing.
TEST(ContactLaw, BlockOfPairsMatchesThePairKernel) {
  const ContactCoefficients k = makeCoefficients(ContactParameters{});
  const std::size_t n = 21;
  std::vector<Lanes8> motion(2 * n), load(2 * n);
  std::vector<double> radius(2 * n), gamma(n);
  std::vector<std::int32_t> first(n), second(n);
  std::vector<std::uint32_t> slot(n);
  std::vector<std::uint8_t> fixed(2 * n, 0);
  fixed[2 * n - 1] = 1;
  ContactBlock block;
  block.reserve(n);
  block.size = n;
  std::vector<Vec3> sep(n);
  for (std::size_t h = 0; h < n; ++h) {
    const std::size_t i = 2 * h, j = 2 * h + 1;
    first[n - 1 - h] = static_cast<std::int32_t>(i);  // the block reaches its pairs through slot
    second[n - 1 - h] = static_cast<std::int32_t>(j);
    gamma[n - 1 - h] = normalDamping(k, 2.0 + 0.1 * h);
    slot[h] = static_cast<std::uint32_t>(n - 1 - h);
    const double a = 0.3 * h, r = 0.995 - 0.0005 * h;  // overlapping by 0.005 to 0.015
    sep[h] = Vec3{std::cos(a) * std::sin(1.0 + a), std::cos(1.0 + a), std::sin(a) * std::sin(1.0 + a)} * r;
    block.dx[h] = sep[h].x; block.dy[h] = sep[h].y; block.dz[h] = sep[h].z;
    block.r2[h] = dot(sep[h], sep[h]);
    radius[i] = 0.45 + 0.01 * h;
    radius[j] = 0.55 - 0.005 * h;
    motion[i].setLinear(Vec3{0.1 + 0.01 * h, -0.2 + 0.003 * h, 0.05 * std::sin(a)} * (h % 3 == 0 ? 30.0 : 1.0));
    motion[j].setLinear(Vec3{-0.03 * h, 0.01, 0.02 * std::cos(a)});
    motion[i].setAngular(Vec3{0.02 * std::cos(a), 0.07 - 0.002 * h, -0.04 + 0.001 * h});
    motion[j].setAngular(Vec3{0.01 * h, -0.03, 0.05 * std::sin(2.0 * a)});
  }
  const BlockPairs pairs{slot.data(), first.data(), second.data(), gamma.data()};
  gatherKinematics(pairs, radius.data(), motion.data(), block);
  applyContactLaw(k, block);
  scatterResults(pairs, fixed.data(), block, load.data());
  for (std::size_t h = 0; h < n; ++h) {
    const std::size_t i = 2 * h, j = 2 * h + 1;
    const double r = std::sqrt(block.r2[h]);
    const Vec3 n_ij = (1.0 / r) * sep[h];
    const Vec3 c_ij = contactVelocity(motion[i].linear(), motion[j].linear(), motion[i].angular(),
                                      motion[j].angular(), radius[i], radius[j], n_ij);
    const PairForce pf =
        contactForce(k, n_ij, radius[i] + radius[j] - r, c_ij, radius[i], radius[j], normalDamping(k, 2.0 + 0.1 * h));
    const double scale = norm(pf.force_on_i);
    ASSERT_GT(scale, 0.0);
    const double tol = 1e-12 * scale;
    const Vec3 f_j = fixed[j] ? Vec3{} : -pf.force_on_i, t_j = fixed[j] ? Vec3{} : pf.torque_on_j;
    for (auto [got, want, what] : {std::tuple{load[i].linear(), pf.force_on_i, "force on i"},
                                   std::tuple{load[i].angular(), pf.torque_on_i, "torque on i"},
                                   std::tuple{load[j].linear(), f_j, "force on j"},
                                   std::tuple{load[j].angular(), t_j, "torque on j"}}) {
      EXPECT_NEAR(got.x, want.x, tol) << "pair " << h << ", " << what;
      EXPECT_NEAR(got.y, want.y, tol) << "pair " << h << ", " << what;
      EXPECT_NEAR(got.z, want.z, tol) << "pair " << h << ", " << what;
    }
    for (std::size_t s : {i, j}) {
      EXPECT_EQ(load[s].v[3], 0.0);
      EXPECT_EQ(load[s].v[7], 0.0);
    }
  }
}
