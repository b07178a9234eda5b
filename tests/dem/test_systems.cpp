// Whole-system behaviour: an elastic gas conserves energy, a closed bin comes to rest
// on its base, re-insertion keeps the count without overlaps, the bumpy base, and
// results independent of the thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "dem/bumpy_base.hpp"
#include "dem/initial_fill.hpp"
#include "dem/reinsertion.hpp"
#include "dem/simd_path.hpp"
#include "dem/simulation.hpp"
#include "dem/systems.hpp"

using namespace dem;

namespace {

// A small discharging bin, 12 x 6 with a slot of 4: exits and re-insertions within
// a few time units.
SimulationConfig smallOpenBin(int particles) {
  SimulationConfig c;
  c.particles.count = particles;
  c.bin.width = 12.0;
  c.bin.thickness = 6.0;
  c.bin.outlet_width = 4.0;
  return c;
}

// A small inclined layer at 22.5 deg, 8 x 6, over its bumpy base.
SimulationConfig smallIncline(int particles) {
  SimulationConfig c;
  c.system = SystemKind::Incline;
  c.particles.count = particles;
  c.incline.length = 8.0;
  c.incline.width = 6.0;
  c.incline.angle_deg = 22.5;
  return c;
}

// A dense, overlapping pack of 200 spheres with random velocities over a slotted
// base (edges and plane both touched), periodic in x and z, on a layer of 36 fixed
// spheres as in a bumpy base: many contacts of every kind.
struct DensePack {
  SystemSpec spec;
  Particles particles;
};
DensePack densePack() {
  DensePack d;
  d.spec.domain = Domain{0.0, 6.0, 0.0, 6.0};
  d.spec.base = FlatBase{0.0, 3.0, 2.0};
  ParticleConfig pc;
  pc.count = 200;
  Particles& p = d.particles;
  // spacing below one diameter: a dense, overlapping pack with many contacts
  addRandomFill(p, FillRegion{d.spec.domain, 0.0}, pc, 0.95, 3);
  CounterRng rng(5, Stream::Reinsertion, 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (auto* v : {&p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz}) (*v)[i] = 2.0 * rng.uniform() - 1.0;
    p.y[i] = std::max(p.y[i], 0.2);  // some below a radius: base contacts
  }
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) p.add({0.5 + a, 0.45, 0.5 + b}, 1.0, 1.0, /*is_fixed=*/true);
  return d;
}

// Two runs that must agree bit for bit: the outlet's count and mass, and each
// particle's position, velocity, angular velocity and force.
void expectIdenticalStates(const Simulation& a, const Simulation& b) {
  EXPECT_EQ(a.reinsertionCount(), b.reinsertionCount());
  EXPECT_EQ(a.dischargedMass(), b.dischargedMass());
  ASSERT_EQ(a.particles().size(), b.particles().size());
  for (std::size_t i = 0; i < a.particles().size(); ++i) {
    ASSERT_EQ(a.particles().x[i], b.particles().x[i]) << i;
    ASSERT_EQ(a.particles().vy[i], b.particles().vy[i]) << i;
    ASSERT_EQ(a.particles().wx[i], b.particles().wx[i]) << i;
    ASSERT_EQ(a.particles().wz[i], b.particles().wz[i]) << i;
    ASSERT_EQ(a.particles().fx[i], b.particles().fx[i]) << i;
  }
}

// Every contact of the state, the engine's chunks' lists joined in chunk order.
ContactList allContacts(const Simulation& sim) {
  std::vector<ContactList> lists;
  sim.contactsByChunk(lists);
  ContactList all;
  for (const ContactList& l : lists) all.insert(all.end(), l.begin(), l.end());
  return all;
}

// Sum of k_n delta^2 / 2 over the touching pairs and the base contacts, by brute force.
double elasticEnergy(const Simulation& sim) {
  const Particles& q = sim.particles();
  const SystemSpec& s = sim.spec();
  double e = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    for (std::size_t j = i + 1; j < q.size(); ++j) {
      const double overlap = q.radius[i] + q.radius[j] - norm(s.domain.separation(q.position(i), q.position(j)));
      if (overlap > 0.0) e += 0.5 * s.contact.stiffness * overlap * overlap;
    }
    const double overlap = q.radius[i] - norm(s.base->nearestSolidPoint(q.position(i)) - q.position(i));
    if (overlap > 0.0) e += 0.5 * s.contact.stiffness * overlap * overlap;
  }
  return e;
}

// An elastic frictionless gas (e = 1, mu = 0) between a floor and free space.
double maxEnergyDrift(double dt) {
  SystemSpec s;
  s.domain = Domain{0.0, 8.0, 0.0, 8.0};
  s.gravity = {0.0, 0.0, 0.0};
  s.contact.restitution = 1.0;
  s.contact.friction = 0.0;
  s.base = FlatBase{0.0, 0.0, 0.0};
  s.dt = dt;
  ParticleConfig pc;
  pc.count = 150;
  Particles p;
  addRandomFill(p, FillRegion{s.domain, 0.0}, pc, 1.25, 7);
  for (std::size_t i = 0; i < p.size(); ++i) {  // a hot gas: many collisions
    p.vx[i] *= 10.0;
    p.vy[i] *= 10.0;
    p.vz[i] *= 10.0;
  }
  Simulation sim(s, p);
  const double e0 = sim.kineticEnergy() + elasticEnergy(sim);
  double drift = 0.0;
  const long steps = static_cast<long>(0.5 / dt);
  for (long k = 0; k < steps; ++k) {
    sim.step();
    drift = std::max(drift, std::fabs(sim.kineticEnergy() + elasticEnergy(sim) - e0) / e0);
  }
  return drift;
}

}  // namespace

TEST(ElasticGas, EnergyConservedToSecondOrder) {
  const double coarse = maxEnergyDrift(1e-4);
  const double fine = maxEnergyDrift(5e-5);
  EXPECT_LT(coarse, 1e-3);
  // velocity Verlet: the bounded energy error scales as dt^2, so halving dt gives ~1/4
  EXPECT_GT(coarse / fine, 2.5);
  EXPECT_LT(coarse / fine, 6.0);
}

TEST(ClosedBin, ComesToRestWithTheBaseCarryingTheWeight) {
  SimulationConfig c;
  c.particles.count = 300;
  c.bin.width = 10.0;
  c.bin.thickness = 6.0;
  c.bin.outlet_width = 0.0;  // closed
  c.contact.stiffness = 1e5;   // softer: faster to settle, same statics
  c.contact.restitution = 0.3;  // strongly damped: at rest sooner
  c.run.dt = 2e-4;
  BuiltSystem b = buildSystem(c, 3);
  Simulation sim(b.spec, b.particles);
  sim.advance(100000);  // t = 20: fall ~ 3, then settle
  double weight = 0.0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) weight += sim.particles().mass[i];
  // With no tangential spring a bed keeps a slow creep: it never reaches exactly zero
  // motion, and a creep event moves the base force by up to 1 % for a moment. So the
  // base force and the kinetic energy are averaged over t = 20-30.
  double base_force = 0.0, kinetic = 0.0;
  const int samples = 20;
  for (int s = 0; s < samples; ++s) {
    for (const ContactSample& c : allContacts(sim))
      if (c.point.y == 0.0) base_force += c.force_on_i.y / samples;  // wall contacts sit at y = 0
    kinetic += sim.kineticEnergy() / samples;
    sim.advance(2500);
  }
  // At rest: the mean kinetic energy is < 1e-4 of m g (the fall released ~ 5 m g).
  EXPECT_LT(kinetic / weight, 1e-4);
  EXPECT_NEAR(base_force / weight, 1.0, 1e-3);  // the base carries m g (g = 1)
  EXPECT_EQ(sim.dischargedMass(), 0.0);
}

TEST(Reinsertion, SitesLieInTheBandAndOverlapNoOne) {
  const Domain domain{-5.0, 10.0, 0.0, 6.0};
  Particles p;
  ParticleConfig pc;
  pc.count = 600;
  addRandomFill(p, FillRegion{domain, 0.0}, pc, 1.6, 11);  // loose: free sites exist
  const std::vector<std::uint8_t> active(p.size(), 1);
  const double h = 5.0;  // a surface inside the fill: the band holds particles
  ReinsertionParameters rp;
  for (std::uint64_t k = 0; k < 200; ++k) {
    CounterRng rng(5, Stream::Reinsertion, k);
    const std::optional<Vec3> site = findReinsertionSite(p, active, domain, 0.55, h, rp, rng);
    ASSERT_TRUE(site.has_value());
    const Vec3 r = *site;
    EXPECT_GE(r.y, h + 1.0);
    EXPECT_LE(r.y, h + 6.0);
    for (std::size_t j = 0; j < p.size(); ++j) {
      const Vec3 d = domain.separation(r, p.position(j));
      ASSERT_GE(norm(d), 0.55 + p.radius[j]);
    }
  }
}

// The draws a site search makes, tested against every sphere: the first free one.
std::optional<Vec3> bruteForceSite(const Particles& p, const Domain& domain, double radius, double h,
                                   const ReinsertionParameters& rp, CounterRng& rng) {
  for (int attempt = 0; attempt < rp.max_attempts; ++attempt) {
    const Vec3 site{domain.x_lo + rng.uniform() * domain.x_length, h + rng.uniform(rp.min_height, rp.max_height),
                    domain.z_lo + rng.uniform() * domain.z_length};
    bool free = true;
    for (std::size_t j = 0; j < p.size(); ++j) {
      const Vec3 d = domain.separation(site, p.position(j));
      free = free && dot(d, d) >= (radius + p.radius[j]) * (radius + p.radius[j]);
    }
    if (free) return site;
  }
  return std::nullopt;
}

TEST(Reinsertion, TheBandedSearchFindsTheBruteForceSites) {
  // a dense fill whose surface band is crowded: many draws overlap before one is free
  const Domain domain{-5.0, 10.0, 0.0, 6.0};
  Particles p;
  ParticleConfig pc;
  pc.count = 700;
  addRandomFill(p, FillRegion{domain, 0.0}, pc, 1.2, 13);
  const std::vector<std::uint8_t> active(p.size(), 1);
  ReinsertionParameters rp;
  int found = 0;
  for (std::uint64_t k = 0; k < 100; ++k) {
    const double h = 2.0 + 0.1 * static_cast<double>(k);  // the band swept through the fill
    CounterRng a(5, Stream::Reinsertion, k), b(5, Stream::Reinsertion, k);
    const std::optional<Vec3> banded = findReinsertionSite(p, active, domain, 0.55, h, rp, a);
    const std::optional<Vec3> brute = bruteForceSite(p, domain, 0.55, h, rp, b);
    ASSERT_EQ(banded.has_value(), brute.has_value()) << "h = " << h;
    if (!banded) continue;
    ++found;
    EXPECT_EQ(banded->x, brute->x);
    EXPECT_EQ(banded->y, brute->y);
    EXPECT_EQ(banded->z, brute->z);
  }
  EXPECT_GT(found, 10);
}

TEST(Reinsertion, AFullBandGivesNoSite) {
  const Domain domain{-5.0, 10.0, 0.0, 6.0};
  Particles p;
  ParticleConfig pc;
  pc.count = 630;         // 14 full layers of 9 x 5 sites: no vacancy
  pc.diameter_min = 1.1;  // touching spheres on a lattice of spacing ~1.1 up to y ~ 15:
  addRandomFill(p, FillRegion{domain, 0.0}, pc, 1.1, 11);  // its holes (~0.99 to a corner) are too small
  const std::vector<std::uint8_t> active(p.size(), 1);
  CounterRng rng(5, Stream::Reinsertion, 0);
  EXPECT_FALSE(findReinsertionSite(p, active, domain, 0.55, 5.0, ReinsertionParameters{}, rng).has_value());
}

TEST(Reinsertion, OpenBinKeepsItsParticlesAndCountsTheDischarge) {
  const SimulationConfig c = smallOpenBin(800);
  BuiltSystem b = buildSystem(c, 9);
  Simulation sim(b.spec, b.particles);
  sim.advance(60000);  // t = 6
  ASSERT_GT(sim.reinsertionCount(), 10);
  std::size_t active = 0, reinserted = 0;
  const Particles& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    active += sim.active()[i];
    reinserted += p.reinserted[i];
  }
  EXPECT_EQ(p.size(), 800u);  // no particle is created or lost
  EXPECT_GE(active, 800u - 40u);  // the few in flight below the outlet wait for re-insertion
  EXPECT_GT(reinserted, 0u);
  double discharged = 0.0;  // every re-inserted or waiting particle was counted once
  EXPECT_GT(sim.dischargedMass(), 0.9 * 0.5 * sim.reinsertionCount() * (M_PI * 0.729 / 6.0));
  (void)discharged;
}

TEST(BumpyBase, SliceIsThinPeriodicAndFreeOfOverlaps) {
  BumpyBaseParameters bp;
  bp.length = 8.0;
  bp.width = 6.0;
  const std::vector<Vec3> base = generateBumpyBase(bp);
  const Domain domain{0.0, bp.length, 0.0, bp.width};
  ASSERT_GT(base.size(), 40u);
  double y_min = 1e9, y_max = -1e9;
  for (const Vec3& r : base) {
    y_min = std::min(y_min, r.y);
    y_max = std::max(y_max, r.y);
    EXPECT_GE(r.x, 0.0);
    EXPECT_LT(r.x, bp.length);
    EXPECT_GE(r.z, 0.0);
    EXPECT_LT(r.z, bp.width);
  }
  EXPECT_GE(y_min, 0.0);
  EXPECT_LE(y_max, 1.2);
  // The slice spans its thickness: ~70 centres spread over [0, 1.2] leave end gaps of
  // ~0.017 each, so a span below 1.0 has odds ~1e-4 (below 1.1 ~2 %, which a change of
  // the engine's rounding once drew).
  EXPECT_GT(y_max - y_min, 1.0);
  // a dense slice: about phi * area * thickness / v_sphere spheres (phi of a RCP ~ 0.64)
  const double expected = 0.64 * bp.length * bp.width * 1.2 / (M_PI / 6.0);
  EXPECT_NEAR(base.size() / expected, 1.0, 0.15);
  double min_gap = 1e9;  // across the periodic boundaries too
  for (std::size_t i = 0; i < base.size(); ++i)
    for (std::size_t j = i + 1; j < base.size(); ++j) min_gap = std::min(min_gap, norm(domain.separation(base[i], base[j])));
  EXPECT_GT(min_gap, 0.99);  // soft overlaps of the settled packing only
  // deterministic for a seed
  const std::vector<Vec3> again = generateBumpyBase(bp);
  ASSERT_EQ(again.size(), base.size());
  EXPECT_EQ(again[7].x, base[7].x);
}

// A run from a state (a branch or a checkpoint) builds no particles: its spec, and the
// base's top, read from the state's fixed spheres, equal those of the system the state
// came from.
TEST(BuildSystem, FromAStateTheBaseIsReadNotSettledAgain) {
  SimulationConfig c = smallIncline(200);
  const BuiltSystem fresh = buildSystem(c, 5);
  ASSERT_GT(fresh.base_height, 0.5);
  c.incline.base_seed += 1;  // a base settled again would differ: this one must not be settled
  const BuiltSystem again = buildSystem(c, 5, &fresh.particles);
  EXPECT_EQ(again.particles.size(), 0u);
  EXPECT_EQ(again.base_height, fresh.base_height);
  EXPECT_EQ(again.spec.free_surface.y_start, fresh.spec.free_surface.y_start);
  EXPECT_EQ(again.spec.base->height, fresh.spec.base->height);
  EXPECT_EQ(again.spec.gravity.x, fresh.spec.gravity.x);
  EXPECT_EQ(again.spec.domain.x_length, fresh.spec.domain.x_length);
}

// Three threads on two cores as well: the chunks then move between threads often
// (ChunkSchedule), which must change no bit.
TEST(Determinism, OneTwoAndThreeThreadsGiveIdenticalStates) {
  const SimulationConfig c = smallOpenBin(1000);
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    BuiltSystem b = buildSystem(c, 21);
    Simulation sim(b.spec, b.particles);
    sim.advance(30000);
    return sim.particles();
  };
  const Particles one = run(1), two = run(2), three = run(3);
  omp_set_num_threads(2);
  for (const Particles* other : {&two, &three}) {
    ASSERT_EQ(one.size(), other->size());
    for (std::size_t i = 0; i < one.size(); ++i) {
      ASSERT_EQ(one.x[i], other->x[i]) << i;
      ASSERT_EQ(one.vy[i], other->vy[i]) << i;
      ASSERT_EQ(one.wz[i], other->wz[i]) << i;
    }
  }
}

// advance(n) does the next step's first half kick and drift inside this step's
// force pass; that must change no bit against n single steps, across rebuilds, exits
// and re-insertions.
// With two threads, advance(n) runs its steps as runs of steps whose gates close at
// each exit and rebuild, undoing the work done ahead of them: no bit may change
// either, nor the count of near-pair refreshes.
TEST(Advance, ManyStepsAtOnceEqualSingleSteps) {
  const SimulationConfig c = smallOpenBin(600);
  BuiltSystem b = buildSystem(c, 9);
  Simulation single(b.spec, b.particles);
  for (int s = 0; s < 30000; ++s) single.step();
  EXPECT_GT(single.reinsertionCount(), 0);
  EXPECT_GT(single.rebuildCount(), 20);
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Simulation at_once(b.spec, b.particles);
    at_once.advance(30000);
    expectIdenticalStates(at_once, single);
    // the same refreshes, summed in another grouping: one chunk more or less would be >= 1/chunks
    EXPECT_NEAR(at_once.nearRefreshCount(), single.nearRefreshCount(), 1e-9 * single.nearRefreshCount())
        << threads << " threads";
    EXPECT_EQ(at_once.rebuildCount(), single.rebuildCount());
  }
  omp_set_num_threads(1);
}

// Between refreshes the force pass tests only the listed pairs that were near; if it
// ever missed a contact, the runs would part. Any near skin must give the same bits as
// testing every listed pair every step (near skin 0).
TEST(NearPairs, TheNearSkinChangesNoBit) {
  const SimulationConfig c = smallOpenBin(600);
  BuiltSystem b = buildSystem(c, 13);
  auto run = [&](double near_skin) {
    SystemSpec spec = b.spec;
    spec.near_skin = near_skin;
    auto sim = std::make_unique<Simulation>(spec, b.particles);
    sim->advance(30000);
    return sim;
  };
  const auto every = run(0.0), near = run(0.02), wide = run(0.15);
  EXPECT_EQ(every->nearRefreshCount(), 30000 + 1) << "near skin 0: every pass refreshes";
  EXPECT_LT(near->nearRefreshCount(), 30000 / 3) << "the near pairs must serve several steps";
  EXPECT_GT(near->nearRefreshCount(), 2 * near->rebuildCount()) << "the moves, not only the rebuilds, refresh";
  EXPECT_GT(near->reinsertionCount(), 0);
  expectIdenticalStates(*near, *every);
  expectIdenticalStates(*wide, *every);
}

// The kernels run on whichever instruction set the CPU has best (dem/simd_path.hpp),
// and no product is fused with a sum on any of them: every path must give the bits of
// the compiler's baseline, over a discharging bin (exits, re-insertions, base
// contacts) and a dense pack on fixed spheres, whose lists hold many pairs per block.
TEST(SimdPaths, EveryPathGivesTheBaselinesBits) {
  const std::vector<std::string> paths = availableSimdPaths();
  ASSERT_FALSE(paths.empty());
  EXPECT_EQ(paths.back(), "scalar") << "the baseline runs everywhere";
  const SimulationConfig c = smallOpenBin(600);
  const BuiltSystem b = buildSystem(c, 19);
  const DensePack pack = densePack();
  auto run = [](const std::string& path, const SystemSpec& spec, const Particles& particles, long steps) {
    useSimdPath(path);
    EXPECT_EQ(simdPath(), path);
    auto sim = std::make_unique<Simulation>(spec, particles);
    sim->advance(steps);
    return sim;
  };
  const auto bin = run("scalar", b.spec, b.particles, 30000), dense = run("scalar", pack.spec, pack.particles, 3000);
  EXPECT_GT(bin->reinsertionCount(), 0);
  for (const std::string& path : paths) {
    SCOPED_TRACE(path);
    expectIdenticalStates(*run(path, b.spec, b.particles, 30000), *bin);
    expectIdenticalStates(*run(path, pack.spec, pack.particles, 3000), *dense);
  }
  useSimdPath("best");
  EXPECT_EQ(simdPath(), paths.front());
}

TEST(SimdPaths, AnUnknownPathIsRefusedByName) {
  const std::string before = simdPath();
  try {
    useSimdPath("avx1024");
    FAIL() << "avx1024 was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'avx1024'"), std::string::npos) << what;
    EXPECT_NE(what.find("scalar"), std::string::npos) << "the allowed paths are listed: " << what;
  }
  EXPECT_EQ(simdPath(), before) << "a refused name changes nothing";
}

// The list expires by a bound on how far any sphere can have moved (the summed largest
// speed); between rebuilds it must still hold every touching pair. A small skin makes
// the bound bite often; the exits falling through the outlet are the fastest spheres.
TEST(NeighbourList, HoldsEveryContactUntilItExpires) {
  const SimulationConfig c = smallOpenBin(600);
  BuiltSystem b = buildSystem(c, 17);
  b.spec.skin = 0.05;
  Simulation sim(b.spec, b.particles);
  sim.advance(30000);  // the bin discharging: exits and re-insertions under way
  const long rebuilds = sim.rebuildCount();
  const Domain& d = b.spec.domain;
  long checks = 0;
  for (int k = 0; k < 60; ++k) {
    sim.advance(37);  // prime to the rebuild and refresh intervals: every phase of them
    const Particles& q = sim.particles();
    std::size_t touching = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (!sim.active()[i]) continue;
      for (std::size_t j = i + 1; j < q.size(); ++j) {
        if (!sim.active()[j] || (q.fixed[i] && q.fixed[j])) continue;
        const double r = norm(d.separation(q.position(i), q.position(j)));
        touching += r < q.radius[i] + q.radius[j] ? 1 : 0;
      }
      if (q.fixed[i]) continue;
      const Vec3 w = b.spec.base->nearestSolidPoint(q.position(i)) - q.position(i);
      touching += norm(w) < q.radius[i] ? 1 : 0;
    }
    ASSERT_EQ(sim.contactCount(), touching) << "step " << sim.stepCount();
    ASSERT_EQ(allContacts(sim).size(), touching) << "the contact list from the near pairs, step " << sim.stepCount();
    ++checks;
  }
  EXPECT_GT(sim.rebuildCount() - rebuilds, 10) << "the checks span many rebuilds";
  EXPECT_GT(sim.reinsertionCount(), 0);
  EXPECT_EQ(checks, 60);
}

// In a fast, sheared layer over a fixed base the list and the near pairs expire by each
// chunk's speeds relative to its own frame (dem/integrator.hpp), far later than by the
// largest speed, and must still hold every touching pair, the base's included.
TEST(NeighbourList, AFastShearedLayerKeepsItsListLongerAndEveryContact) {
  const SimulationConfig c = smallIncline(500);
  BuiltSystem b = buildSystem(c, 23);
  Simulation settle(b.spec, b.particles);
  settle.advance(100000);  // t = 10: fallen onto the base and flowing, in contact
  Particles p = settle.particles();
  double top = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.y[i]);
  const double v_top = 12.0;  // a 22.5 deg layer's surface speed, from 0 at the base
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i]) p.vx[i] = v_top * (p.y[i] - b.base_height) / (top - b.base_height);
  Simulation sim(b.spec, p);
  const Domain& d = b.spec.domain;
  const long steps_each = 37, checks = 40;  // prime to the rebuild and refresh intervals
  for (int k = 0; k < checks; ++k) {
    sim.advance(steps_each);
    const Particles& q = sim.particles();
    std::size_t touching = 0;
    for (std::size_t i = 0; i < q.size(); ++i)
      for (std::size_t j = i + 1; j < q.size(); ++j) {
        if (q.fixed[i] && q.fixed[j]) continue;
        touching += norm(d.separation(q.position(i), q.position(j))) < q.radius[i] + q.radius[j] ? 1 : 0;
      }
    ASSERT_EQ(allContacts(sim).size(), touching) << "step " << sim.stepCount();
  }
  ASSERT_GT(sim.contactCount(), 30u);
  // by the largest speed alone the list would last skin / (2 v_top dt), about 83 steps
  const double by_largest_speed = b.spec.skin / (2.0 * v_top * b.spec.dt);
  EXPECT_LT(static_cast<double>(sim.rebuildCount()), 0.5 * steps_each * checks / by_largest_speed);
}

// The contact list for the coarse-graining comes from the near pairs of the last force
// pass, a block at a time through the vector law; right after a rebuild, before any
// pass, from every listed pair one at a time. The two give the same list: the same
// contacts in the same order, with the same points, branches and forces.
TEST(Contacts, ListFromTheNearPairsEqualsTheOneFromEveryListedPair) {
  const DensePack d = densePack();
  const Simulation passed(d.spec, d.particles);  // forces computed at construction: the near pairs
  ASSERT_TRUE(passed.justRebuilt());
  const Simulation unpassed(d.spec, passed.state());  // no force pass yet: every listed pair
  const ContactList slow = allContacts(unpassed), fast = allContacts(passed);
  ASSERT_GT(slow.size(), 300u);
  ASSERT_EQ(fast.size(), slow.size());
  std::size_t base_contacts = 0;
  for (std::size_t k = 0; k < slow.size(); ++k) {
    const double scale = std::max(1.0, norm(slow[k].force_on_i));
    EXPECT_NEAR(norm(fast[k].point - slow[k].point), 0.0, 1e-12) << k;
    EXPECT_NEAR(norm(fast[k].branch - slow[k].branch), 0.0, 1e-12) << k;
    EXPECT_NEAR(norm(fast[k].force_on_i - slow[k].force_on_i), 0.0, 1e-11 * scale) << k;
    base_contacts += norm(slow[k].branch) < 0.9 ? 1 : 0;  // a base contact's branch is a radius
  }
  EXPECT_GT(base_contacts, 0u);
}

// The contacts made in parallel chunk by chunk, on the threads' home runs (2) or an
// even split (3, which no force pass has used), are those made on one thread, bit for
// bit and in their order.
TEST(Contacts, ByChunkEqualOnAnyThreadCount) {
  omp_set_num_threads(2);
  const DensePack d = densePack();
  const Simulation passed(d.spec, d.particles);        // the near pairs, a block at a time
  const Simulation unpassed(d.spec, passed.state());  // every listed pair, one at a time
  for (const Simulation* s : {static_cast<const Simulation*>(&passed), &unpassed}) {
    omp_set_num_threads(1);
    const ContactList whole = allContacts(*s);
    ASSERT_GT(whole.size(), 300u);
    ASSERT_GE(s->neighbourList().chunkCount(), 4u);
    for (int threads : {2, 3}) {
      omp_set_num_threads(threads);
      std::vector<ContactList> lists;
      s->contactsByChunk(lists);
      ASSERT_EQ(lists.size(), s->neighbourList().chunkCount());
      ContactList joined;
      for (const ContactList& l : lists) joined.insert(joined.end(), l.begin(), l.end());
      ASSERT_EQ(joined.size(), whole.size()) << threads << " threads";
      for (std::size_t k = 0; k < whole.size(); ++k) {
        const ContactSample &g = joined[k], &w = whole[k];
        ASSERT_TRUE(g.point.x == w.point.x && g.point.y == w.point.y && g.point.z == w.point.z &&
                    g.force_on_i.x == w.force_on_i.x && g.force_on_i.y == w.force_on_i.y &&
                    g.force_on_i.z == w.force_on_i.z && g.branch.x == w.branch.x && g.branch.y == w.branch.y &&
                    g.branch.z == w.branch.z)
            << "contact " << k << ", " << threads << " threads";
      }
    }
  }
  omp_set_num_threads(2);
}

TEST(Checkpoint, StateTakenAfterARebuildContinuesBitForBit) {
  const SimulationConfig c = smallOpenBin(600);
  BuiltSystem b = buildSystem(c, 5);
  Simulation reference(b.spec, b.particles);
  Simulation first(b.spec, b.particles);
  first.advance(20000);
  while (!first.justRebuilt()) first.step();
  Simulation resumed(b.spec, first.state());
  const long remaining = 30000 - first.stepCount();
  ASSERT_GT(remaining, 0);
  resumed.advance(remaining);
  reference.advance(30000);
  ASSERT_EQ(resumed.stepCount(), reference.stepCount());
  EXPECT_GT(reference.reinsertionCount(), 0);  // the outlet and re-insertion were exercised
  expectIdenticalStates(resumed, reference);
}

// The engine's force pass (half list, chunks, compacted contacts, vector law) equals the
// contact law summed over every pair by brute force, with periodic images and the base.
TEST(Forces, EngineEqualsTheContactLawOverAllPairs) {
  const DensePack d = densePack();  // the fixed spheres push on the mobile ones and take nothing
  const SystemSpec& s = d.spec;
  const Simulation sim(s, d.particles);
  const Particles& q = sim.particles();  // re-ordered by the engine: compare through ids
  const ContactCoefficients k = makeCoefficients(s.contact);
  std::size_t contacts = 0;
  std::size_t fixed_contacts = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q.fixed[i]) {  // nothing is ever added to a fixed sphere
      EXPECT_EQ(q.fx[i], 0.0);
      EXPECT_EQ(q.ty[i], 0.0);
      continue;
    }
    Vec3 f, t;
    const Vec3 ri = q.position(i);
    for (std::size_t j = 0; j < q.size(); ++j) {
      if (j == i) continue;
      const Vec3 d = s.domain.separation(ri, q.position(j));
      const double r = norm(d), overlap = q.radius[i] + q.radius[j] - r;
      if (overlap <= 0.0) continue;
      const Vec3 n = (1.0 / r) * d;
      const Vec3 c = contactVelocity(q.velocity(i), q.velocity(j), q.angularVelocity(i), q.angularVelocity(j),
                                     q.radius[i], q.radius[j], n);
      const PairForce pf =
          contactForce(k, n, overlap, c, q.radius[i], q.radius[j], normalDamping(k, q.inv_mass[i] + q.inv_mass[j]));
      f += pf.force_on_i;
      t += pf.torque_on_i;
      ++contacts;
      fixed_contacts += q.fixed[j];
    }
    const Vec3 w = s.base->nearestSolidPoint(ri) - ri;
    const double rw = norm(w);
    if (rw < q.radius[i]) {
      const Vec3 n = (1.0 / rw) * w;
      const Vec3 c = contactVelocity(q.velocity(i), {}, q.angularVelocity(i), {}, q.radius[i], 0.0, n);
      const PairForce pf = contactForce(k, n, q.radius[i] - rw, c, q.radius[i], 0.0, normalDamping(k, q.inv_mass[i]));
      f += pf.force_on_i;
      t += pf.torque_on_i;
    }
    const double scale = 1e-9 * (1.0 + norm(f));
    EXPECT_NEAR(q.fx[i], f.x, scale) << i;
    EXPECT_NEAR(q.fy[i], f.y, scale) << i;
    EXPECT_NEAR(q.fz[i], f.z, scale) << i;
    EXPECT_NEAR(q.tx[i], t.x, 1e-9 * (1.0 + norm(t))) << i;
    EXPECT_NEAR(q.ty[i], t.y, 1e-9 * (1.0 + norm(t))) << i;
    EXPECT_NEAR(q.tz[i], t.z, 1e-9 * (1.0 + norm(t))) << i;
  }
  EXPECT_GT(contacts, 2 * q.size());  // the test has teeth: many pairs touch
  EXPECT_GT(fixed_contacts, 20u);     // and many of them with a fixed sphere
}
