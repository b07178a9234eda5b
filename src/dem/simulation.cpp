#include "dem/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dem/contact_block.hpp"
#include "dem/spatial_order.hpp"

namespace dem {
namespace {

// Parking place of a particle that has left: far below everything, inactive.
constexpr double kParkedHeight = -1.0e6;
// Cell of the spatial order: about one list cut-off (2 R_max + skin), so a particle's
// neighbours lie in the cells next to its own.
constexpr double kSortCellSize = 1.3;
// Owners per block of the force pass (see computeForces).
constexpr std::size_t kOwnerBlock = 128;

// r_j - r_i at the nearest periodic image (Domain::nearImage in x and z); returns its
// square. The one form of the distance test: the refresh and the near pairs' test must
// give the same bits (NearPairs.TheNearSkinChangesNoBit).
[[gnu::always_inline]] inline double pairSeparation(const double* x, const double* y, const double* z, double Lx,
                                                    double Lz, std::size_t i, std::size_t j, double& dx, double& dy,
                                                    double& dz) {
  dx = Domain::nearImage(x[j] - x[i], Lx);
  dy = y[j] - y[i];
  dz = Domain::nearImage(z[j] - z[i], Lz);
  return dx * dx + dy * dy + dz * dz;
}

// The near pairs [b, e) of a block that touch, compacted: r_j - r_i and its square
// at nh in dx, dy, dz, r2, the pair's index at nh in slot; returns their number. A
// function of its own with unaliased pointers: inside the force pass's lambda the
// compiler reloads the periods and the end after every store.
std::size_t touchingNearPairs(const double* __restrict x, const double* __restrict y, const double* __restrict z,
                              const double* __restrict R, double Lx, double Lz, const std::int32_t* __restrict ni,
                              const std::int32_t* __restrict nj, std::size_t b, std::size_t e,
                              double* __restrict dx, double* __restrict dy, double* __restrict dz,
                              double* __restrict r2, std::uint32_t* __restrict slot) {
  std::size_t nh = 0;
  for (std::size_t h = b; h < e; ++h) {
    const std::size_t i = static_cast<std::size_t>(ni[h]), j = static_cast<std::size_t>(nj[h]);
    double sx, sy, sz;
    const double d2 = pairSeparation(x, y, z, Lx, Lz, i, j, sx, sy, sz), rc = R[i] + R[j];
    dx[nh] = sx; dy[nh] = sy; dz[nh] = sz; r2[nh] = d2;
    slot[nh] = static_cast<std::uint32_t>(h);
    nh += d2 < rc * rc ? 1 : 0;
  }
  return nh;
}

class ScopedTimer {
 public:
  explicit ScopedTimer(double& total) : total_(total), start_(omp_get_wtime()) {}
  ~ScopedTimer() { total_ += omp_get_wtime() - start_; }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double& total_;
  double start_;
};

}  // namespace

Simulation::Simulation(SystemSpec spec, Particles particles)
    : spec_(std::move(spec)), p_(std::move(particles)), active_(p_.size(), 1) {
  initialise(/*compute_forces=*/true);
}

Simulation::Simulation(SystemSpec spec, SimulationState state)
    : spec_(std::move(spec)), p_(std::move(state.particles)), active_(std::move(state.active)) {
  if (active_.size() != p_.size()) throw std::invalid_argument("checkpoint: active flags do not match the particles");
  time_ = state.time;
  steps_ = state.steps;
  discharged_mass_ = state.discharged_mass;
  reinsertions_ = state.reinsertions;
  reinsertion_attempts_ = state.reinsertion_attempts;
  // Parked particles of the state are re-inserted by the first rebuild, as they
  // would have been; a state taken right after a rebuild has none.
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (!active_[i]) pending_.push_back(i);
  if (!pending_.empty()) throw std::invalid_argument("checkpoint: state was not taken right after a rebuild");
  // The stored forces are those of the half-step velocities, as the next kick needs:
  // they are kept, not recomputed.
  initialise(/*compute_forces=*/false);
  rebuilds_ = state.rebuilds;
}

void Simulation::initialise(bool compute_forces) {
  if (spec_.contact.damping_model == DampingModel::MeanPair && spec_.contact.mean_pair_mass <= 0.0)
    spec_.contact.mean_pair_mass = 0.5 * M_PI / 6.0;  // two spheres of d = rho = 1
  coefficients_ = makeCoefficients(spec_.contact);
  if (compute_forces)
    for (auto* f : {&p_.fx, &p_.fy, &p_.fz, &p_.tx, &p_.ty, &p_.tz}) std::fill(f->begin(), f->end(), 0.0);
  pullMotion();
  rebuild();
  if (compute_forces) computeForces(AfterForces::Nothing);
  publishMotion();
}

void Simulation::pullMotion() {
  motion_.resize(p_.size());
  load_.resize(p_.size());
  for (std::size_t i = 0; i < p_.size(); ++i) {
    motion_[i].setLinear(p_.velocity(i));
    motion_[i].setAngular(p_.angularVelocity(i));
    load_[i].setLinear({p_.fx[i], p_.fy[i], p_.fz[i]});
    load_[i].setAngular({p_.tx[i], p_.ty[i], p_.tz[i]});
  }
}

void Simulation::publishMotion() {
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const Lanes8 &m = motion_[i], &l = load_[i];
    p_.vx[i] = m.v[0]; p_.vy[i] = m.v[1]; p_.vz[i] = m.v[2];
    p_.wx[i] = m.v[4]; p_.wy[i] = m.v[5]; p_.wz[i] = m.v[6];
    p_.fx[i] = l.v[0]; p_.fy[i] = l.v[1]; p_.fz[i] = l.v[2];
    p_.tx[i] = l.v[4]; p_.ty[i] = l.v[5]; p_.tz[i] = l.v[6];
  }
}

SimulationState Simulation::state() const {
  if (!justRebuilt()) throw std::logic_error("Simulation::state() is only exact right after a rebuild");
  return SimulationState{p_, active_, time_, steps_, discharged_mass_, reinsertions_, reinsertion_attempts_, rebuilds_};
}

void Simulation::advance(long steps) {
  // Between two steps of one call nobody looks, so the first half kick and drift of
  // the next step run in the force pass of this one, while its particles are in cache;
  // and the steps that need no exit handled and no rebuild run as one run of steps
  // (runSteps), one parallel region over many force passes.
  std::optional<DriftSummary> drifted;
  std::optional<StepNeeds> begun;  // the next step's bookkeeping, when a closed gate did it
  for (long done = 0; done < steps;) {
    if (!drifted) {
      ScopedTimer t(timers_.integrate);
      drifted = kickAndDrift();
    }
    const StepNeeds needs = begun ? *begun : beginStep(*drifted);
    begun.reset();
    if (needs.serial() || done + 1 == steps) {
      drifted = finishStep(needs, /*drift_next=*/done + 1 < steps);
      ++done;
      continue;
    }
    const StepRun run = runSteps(steps - done);
    done += run.steps;
    drifted = run.drifted;
    begun = run.next;
  }
  publishMotion();
}

void Simulation::step() {
  step(std::nullopt, /*drift_next=*/false);
  publishMotion();
}

std::optional<Simulation::DriftSummary> Simulation::step(std::optional<DriftSummary> drifted, bool drift_next) {
  if (!drifted) {
    ScopedTimer t(timers_.integrate);
    drifted = kickAndDrift();
  }
  return finishStep(beginStep(*drifted), drift_next);
}

// No sphere has moved further than the sum of dt times the largest speed of each drift
// since the list was built, so no pair has closed more than twice that: the list holds
// while that stays below the skin (the margin covers the rounding of the positions).
// The same per chunk for its near pairs, in chunkForces.
Simulation::StepNeeds Simulation::beginStep(const DriftSummary& drifted) {
  double max_speed_sq = 0.0;
  for (std::size_t c = 0; c < list_.chunkCount(); ++c) max_speed_sq = std::max(max_speed_sq, chunk_speed_sq_[c]);
  list_travel_ += spec_.dt * std::sqrt(max_speed_sq);
  ++steps_since_build_;
  StepNeeds needs;
  needs.list_expired = 2.0 * list_travel_ + 1e-9 >= spec_.skin;
  needs.exit = spec_.outlet && spec_.base && drifted.lowest_y < spec_.base->height - spec_.outlet->exit_depth;
  needs.reinsertion_due = reinsertionDue();
  return needs;
}

bool Simulation::reinsertionDue() const {
  return !pending_.empty() && steps_since_build_ >= spec_.rebuild_delay_steps;
}

std::optional<Simulation::DriftSummary> Simulation::finishStep(const StepNeeds& needs, bool drift_next) {
  if (needs.exit) {
    ScopedTimer t(timers_.outlet);
    handleOutlet();
  }
  if (needs.list_expired || reinsertionDue()) {  // an exit just handled may make one due
    ScopedTimer t(timers_.neighbour);
    rebuild();
  }
  std::optional<DriftSummary> next;
  {
    ScopedTimer t(timers_.forces);
    next = computeForces(drift_next ? AfterForces::KickAndDriftAhead : AfterForces::Kick);
  }
  ++steps_;
  time_ = steps_ * spec_.dt;
  return next;
}

VerletArrays Simulation::verletArrays() {
  return VerletArrays{p_.x.data(),        p_.y.data(),           p_.z.data(),   motion_.data(), load_.data(),
                      p_.inv_mass.data(), p_.inv_inertia.data(), mobile_.data()};
}

Simulation::DriftSummary Simulation::kickAndDrift() {
  const VerletArrays a = verletArrays();
  const VerletConstants vc{spec_.dt, spec_.gravity};
  const int nt = omp_get_max_threads();
  schedule_.start(chunk_cost_, nt);
#pragma omp parallel num_threads(nt)
  {
    // the particles of this thread's home run of chunks, as in the force pass: they
    // stay in its cache (with fewer threads than planned, each takes several runs)
    const int here = omp_get_num_threads();
    for (int u = omp_get_thread_num(); u < nt; u += here)
      for (std::size_t c = schedule_.homeBegin(u); c < schedule_.homeEnd(u); ++c) {
        const DriftResult r = dem::kickAndDrift(a, vc, 1, list_.chunkBegin(c), list_.chunkBegin(c + 1));
        chunk_speed_sq_[c] = r.max_speed_sq;
        chunk_lowest_[c] = r.lowest_y;
      }
  }
  return lowestDrifted();
}

void Simulation::handleOutlet() {
  if (!spec_.outlet || !spec_.base) return;
  const double exit_y = spec_.base->height - spec_.outlet->exit_depth;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (!active_[i] || p_.fixed[i] || p_.y[i] >= exit_y) continue;
    discharged_mass_ += p_.mass[i];
    active_[i] = 0;
    mobile_[i] = 0.0;
    p_.y[i] = kParkedHeight;
    motion_[i] = Lanes8{};
    load_[i] = Lanes8{};
    pending_.push_back(i);
  }
}

void Simulation::rebuild() {
  const Domain& d = spec_.domain;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (!active_[i]) continue;
    p_.x[i] = d.wrapX(p_.x[i]);
    p_.z[i] = d.wrapZ(p_.z[i]);
  }
  if (!pending_.empty()) {
    const double h = freeSurface();
    std::vector<std::size_t> still_waiting;
    for (std::size_t i : pending_) {
      // one random stream per re-insertion attempt: reproducible for any thread count
      CounterRng rng(spec_.seed, Stream::Reinsertion, static_cast<std::uint64_t>(reinsertion_attempts_++));
      const std::optional<Vec3> r = findReinsertionSite(p_, active_, d, p_.radius[i], h, *spec_.outlet, rng);
      if (!r) {
        still_waiting.push_back(i);
        continue;
      }
      p_.x[i] = r->x; p_.y[i] = r->y; p_.z[i] = r->z;
      p_.reinserted[i] = 1;
      active_[i] = 1;
      ++reinsertions_;
    }
    pending_ = still_waiting;
    if (pending_.empty()) {
      waiting_since_ = -1.0;
    } else if (waiting_since_ < 0.0) {
      waiting_since_ = time_;
    } else if (time_ - waiting_since_ > spec_.outlet->max_wait_time) {
      throw std::runtime_error("re-insertion: no free site " + std::to_string(spec_.outlet->min_height) + " to " +
                               std::to_string(spec_.outlet->max_height) + " above the free surface y = " +
                               std::to_string(h) + " for " + std::to_string(spec_.outlet->max_wait_time) +
                               " time units (t = " + std::to_string(time_) + ")");
    }
  }
  // Near in space, near in memory; the exits still waiting follow their particles.
  publishMotion();
  const std::vector<std::size_t> order = spatialOrder(p_, active_, d, kSortCellSize);
  reorder(order, p_, active_);
  pullMotion();
  mobile_.resize(p_.size());
  for (std::size_t i = 0; i < p_.size(); ++i) mobile_[i] = active_[i] && !p_.fixed[i] ? 1.0 : 0.0;
  if (!pending_.empty()) {
    std::vector<std::size_t> new_index(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) new_index[order[k]] = k;
    for (std::size_t& i : pending_) i = new_index[i];
  }
  list_.build(p_, active_, d, spec_.skin);
  near_i_.resize(list_.pairCount());
  near_j_.resize(list_.pairCount());
  near_gamma_.resize(list_.pairCount());
  near_end_.resize(p_.size());
  near_state_.assign(list_.chunkCount(), NearState{});  // every chunk refreshes in the next pass
  chunk_speed_sq_.assign(list_.chunkCount(), 0.0);
  chunk_lowest_.assign(list_.chunkCount(), 1e300);
  largest_mobile_radius_ = 0.0;
  for (std::size_t c = 0; c < list_.chunkCount(); ++c)
    for (std::size_t i = list_.chunkBegin(c); i < list_.chunkBegin(c + 1); ++i) {
      if (mobile_[i] == 0.0) continue;
      chunk_lowest_[c] = std::min(chunk_lowest_[c], p_.y[i]);
      largest_mobile_radius_ = std::max(largest_mobile_radius_, p_.radius[i]);
    }
  list_travel_ = 0.0;
  // gamma_n depends on the pair only: once per build, not once per step; one flat
  // (vector) loop over the slots, not an inner loop of four or five per owner
  const std::int32_t* nb = list_.neighbours().data();
  const std::int32_t* own = list_.owners().data();
  const double* inv_mass = p_.inv_mass.data();
  const std::size_t pairs = list_.pairCount();
  pair_damping_.resize(pairs);
  double* gamma = pair_damping_.data();
  const ContactCoefficients kc = coefficients_;
#pragma omp parallel for schedule(static) firstprivate(nb, own, inv_mass, gamma, kc)  // private: no reload per slot
  for (std::size_t k = 0; k < pairs; ++k) gamma[k] = normalDamping(kc, inv_mass[own[k]] + inv_mass[nb[k]]);
  // Work per chunk, prefix sums for the schedule's home runs, in units of one listed
  // pair's distance test (profile of the bin): a contact about 4, the kicks and drift
  // of a sphere about 2.
  chunk_cost_.assign(list_.chunkCount() + 1, 0);
  for (std::size_t c = 0; c < list_.chunkCount(); ++c) {
    const std::size_t b = list_.chunkBegin(c), e = list_.chunkBegin(c + 1);
    std::size_t touching = 0;
    for (std::size_t i = b; i < e; ++i) touching += list_.touchingAtBuild(i);
    chunk_cost_[c + 1] = chunk_cost_[c] + (list_.begin(e) - list_.begin(b)) + 4 * touching + 2 * (e - b);
  }
  steps_since_build_ = 0;
  ++rebuilds_;
}

double Simulation::freeSurface() const {
  return freeSurfaceHeight(p_, active_, spec_.domain, spec_.free_surface);
}

// Calls visit(Touch) for each pair owned by i that touches, then for the base.
template <typename Visit>
void Simulation::forEachContactOf(std::size_t i, Visit&& visit) const {
  const Domain& d = spec_.domain;
  const double xi = p_.x[i], yi = p_.y[i], zi = p_.z[i];
  const double Ri = p_.radius[i];
  const auto& nb = list_.neighbours();
  for (std::size_t k = list_.begin(i); k < list_.end(i); ++k) {
    const std::size_t j = static_cast<std::size_t>(nb[k]);
    const double dx = Domain::nearImage(p_.x[j] - xi, d.x_length);
    const double dy = p_.y[j] - yi;
    const double dz = Domain::nearImage(p_.z[j] - zi, d.z_length);
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double rc = Ri + p_.radius[j];
    if (r2 >= rc * rc) continue;
    const double inv_r = 1.0 / std::sqrt(r2);
    visit(Touch{static_cast<long>(k), static_cast<long>(j), Vec3{dx * inv_r, dy * inv_r, dz * inv_r},
                rc - r2 * inv_r, Vec3{xi + dx, yi + dy, zi + dz}, p_.radius[j], pair_damping_[k]});
  }
  if (const std::optional<Touch> c = baseTouch(i)) visit(*c);
}

inline std::optional<Simulation::Touch> Simulation::baseTouch(std::size_t i) const {
  const double Ri = p_.radius[i];
  if (!spec_.base || p_.y[i] - spec_.base->height >= Ri) return std::nullopt;
  const Vec3 ri = p_.position(i);
  const Vec3 q = spec_.base->nearestSolidPoint(ri);
  const Vec3 dq = q - ri;
  const double r2 = dot(dq, dq);
  if (r2 >= Ri * Ri || r2 <= 0.0) return std::nullopt;
  const double r = std::sqrt(r2);
  return Touch{-1L, -1L, (1.0 / r) * dq, Ri - r, q, 0.0, normalDamping(coefficients_, p_.inv_mass[i])};
}

inline PairForce Simulation::forceOn(std::size_t i, const Touch& c) const {
  const std::size_t j = static_cast<std::size_t>(c.j);
  const Lanes8& mi = motion_[i];
  const Vec3 rel = c.j >= 0 ? contactVelocity(mi.linear(), motion_[j].linear(), mi.angular(), motion_[j].angular(),
                                              p_.radius[i], c.R_j, c.n_ij)
                            : contactVelocity(mi.linear(), {}, mi.angular(), {}, p_.radius[i], 0.0, c.n_ij);
  return contactForce(coefficients_, c.n_ij, c.overlap, rel, p_.radius[i], c.R_j, c.gamma_n);
}

// Chunk c's pairs, each once and added to both spheres (race-free by the chunks' order):
// a branch-free distance test, then the law on the touching pairs (src/dem/README.md).
void Simulation::chunkForces(std::size_t c, bool in_step, ForceScratch& scratch) {
  const double Lx = spec_.domain.x_length, Lz = spec_.domain.z_length;
  const std::int32_t* nb = list_.neighbours().data();
  const std::int32_t* own = list_.owners().data();
  const double *x = p_.x.data(), *y = p_.y.data(), *z = p_.z.data(), *R = p_.radius.data();
  const Lanes8* motion = motion_.data();
  Lanes8* load = load_.data();
  const std::uint8_t* fixed = p_.fixed.data();
  const std::uint8_t* active = active_.data();
  const double* gamma = pair_damping_.data();
  const ContactCoefficients kc = coefficients_;
  const double near_gap = spec_.near_skin;
  std::int32_t *near_i = near_i_.data(), *near_j = near_j_.data();
  double* near_gamma = near_gamma_.data();
  std::vector<std::uint32_t>& slot = scratch.slot;
  ContactBlock& q = scratch.block;

  NearState& near = near_state_[c];
  near.travel_before = near.travel;
  near.refresh_before = near.refresh;
  near.refreshed = 0;
  if (in_step) {
    const std::size_t chunks = list_.chunkCount();
    const double s2 = std::max(chunk_speed_sq_[c], c + 1 < chunks ? chunk_speed_sq_[c + 1] : 0.0);
    near.travel += spec_.dt * std::sqrt(s2);
    if (2.0 * near.travel + 1e-9 >= spec_.near_skin) near.refresh = 1;
  }
  const bool refresh = near.refresh != 0;
  // The base's test per sphere only where a sphere of the chunk may reach it (in the
  // bin, the lowest few chunks): a sphere whose centre is R_max above it misses it.
  const bool base_in_reach = spec_.base && chunk_lowest_[c] - spec_.base->height < largest_mobile_radius_;
  for (std::size_t i0 = list_.chunkBegin(c); i0 < list_.chunkBegin(c + 1); i0 += kOwnerBlock) {
    const std::size_t i1 = std::min(i0 + kOwnerBlock, list_.chunkBegin(c + 1));
    // Branch-free distance test over the block's pairs, compacting the touching ones
    // (slot: their place among the near pairs). Fixed owners own no pair; an owner
    // that has left (parked far below) touches nothing.
    const std::size_t b = list_.begin(i0), e = list_.begin(i1);
    q.reserve(e - b);  // room for every pair: the compaction writes before it knows
    if (slot.size() < e - b) slot.resize(e - b);
    std::size_t nh = 0;
    if (refresh) {
      // every listed pair, keeping the near ones in place from b on (a touching pair
      // is near)
      std::size_t nn = b;
      for (std::size_t k = b; k < e; ++k) {
        const std::int32_t i = own[k], j = nb[k];
        double sx, sy, sz;
        const double r2 =
            pairSeparation(x, y, z, Lx, Lz, static_cast<std::size_t>(i), static_cast<std::size_t>(j), sx, sy, sz);
        const double rc = R[i] + R[j], rn = rc + near_gap;
        q.dx[nh] = sx; q.dy[nh] = sy; q.dz[nh] = sz; q.r2[nh] = r2;
        near_i[nn] = i; near_j[nn] = j; near_gamma[nn] = gamma[k];
        slot[nh] = static_cast<std::uint32_t>(nn);
        nn += r2 < rn * rn ? 1 : 0;
        nh += r2 < rc * rc ? 1 : 0;
      }
      near_end_[i0] = static_cast<std::uint32_t>(nn);
    } else {
      nh = touchingNearPairs(x, y, z, R, Lx, Lz, near_i, near_j, b, near_end_[i0], q.dx.data(), q.dy.data(),
                             q.dz.data(), q.r2.data(), slot.data());
    }
    q.size = nh;
    // The contact law on each touching pair, added to both spheres, in three flat
    // passes: gather each pair's kinematics, the law itself as one vector loop over
    // the block's contacts, then add the results to both spheres.
    // Each sphere's (v, w) and (f, T) is one line (dem/lanes8.hpp): a pair reads
    // two lines in the gather and updates two in the scatter.
    const BlockPairs pairs{slot.data(), near_i, near_j, near_gamma};
    gatherKinematics(pairs, R, motion, q);
    applyContactLaw(kc, q);
    scatterResults(pairs, fixed, q, load);
    if (!base_in_reach) continue;
    for (std::size_t i = i0; i < i1; ++i) {
      if (!active[i] || fixed[i]) continue;
      if (const std::optional<Touch> t = baseTouch(i)) {
        const PairForce pf = forceOn(i, *t);
        load[i].setLinear(load[i].linear() + pf.force_on_i);
        load[i].setAngular(load[i].angular() + pf.torque_on_i);
      }
    }
  }
  if (refresh) {
    near.refresh = 0;
    near.travel = 0.0;
    near.refreshed = 1;
    ++scratch.refreshes;
  }
}

// A sphere's sum is complete once its own chunk and the one before have run: the
// task of odd chunk c then gives the second half kick to chunks c and c + 1 (and
// chunk 1's task to chunk 0), which no task still running reads; and
// (KickAndDriftAhead) the next step's first half kick and drift.
void Simulation::chunkTask(std::size_t c, AfterForces after, ForceScratch& scratch) {
  chunkForces(c, after != AfterForces::Nothing, scratch);
  if (c % 2 == 0 || after == AfterForces::Nothing) return;
  const VerletArrays va = verletArrays();
  const VerletConstants vc{spec_.dt, spec_.gravity};
  auto finish = [&](std::size_t f) {
    const std::size_t b = list_.chunkBegin(f), e = list_.chunkBegin(f + 1);
    if (after != AfterForces::KickAndDriftAhead) return halfKicks(va, vc, b, e);
    const DriftResult r = dem::kickAndDrift(va, vc, 2, b, e);
    chunk_speed_sq_[f] = r.max_speed_sq;  // each chunk is finished once per pass
    chunk_lowest_[f] = r.lowest_y;
  };
  if (c == 1) finish(0);
  finish(c);
  if (c + 1 < list_.chunkCount()) finish(c + 1);
}

Simulation::DriftSummary Simulation::lowestDrifted() const {
  return DriftSummary{*std::min_element(chunk_lowest_.begin(), chunk_lowest_.end())};
}

// One force pass. Chunks of one parity touch disjoint spheres, and an odd chunk runs
// only after the even ones beside it (ChunkSchedule): which thread runs each changes
// nothing in the result.
template <typename Gate>
void Simulation::forcePasses(long steps, AfterForces last, Gate&& gate) {
  const int nt = omp_get_max_threads();
  if (scratch_.size() < static_cast<std::size_t>(nt)) scratch_.resize(nt);
  for (ForceScratch& f : scratch_) f.refreshes = 0;
  schedule_.startSteps(chunk_cost_, nt, steps);
#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num();
    schedule_.workSteps(
        t, omp_get_num_threads(),
        [&](std::size_t c, long k) {
          chunkTask(c, k + 1 < steps ? AfterForces::KickAndDriftAhead : last, scratch_[t]);
        },
        gate);
  }
}

std::optional<Simulation::DriftSummary> Simulation::computeForces(AfterForces after) {
  forcePasses(1, after, [](long) { return true; });  // one step: no gate is asked
  schedule_.finishSteps();
  countRefreshes(0);
  if (after != AfterForces::KickAndDriftAhead) return std::nullopt;
  return lowestDrifted();
}

void Simulation::countRefreshes(long thrown_away) {
  long refreshed = -thrown_away;
  for (const ForceScratch& f : scratch_) refreshed += f.refreshes;
  near_refreshes_ += static_cast<double>(refreshed) / static_cast<double>(list_.chunkCount());
}

// Steps whose bookkeeping needs nothing serial, as one parallel region: the first
// (begun by the caller) and as many after it as their gates let through, up to
// max_steps. Each step's gate (beginStep) is checked by the thread that finishes the
// step before; a gate that closes ends the run, and the even chunks that ran ahead of
// it are undone: their loads are zeroed again (the drift before had zeroed every
// load) and their near pairs' travel and refresh flag put back. (Near pairs refreshed
// ahead are kept: taken later than the ones they replace, they hold every pair that
// touches for at least as long.) The step with the closed gate is then run serially
// by the caller, with the bookkeeping its gate did.
Simulation::StepRun Simulation::runSteps(long max_steps) {
  StepRun out;
  {
    ScopedTimer timer(timers_.forces);
    forcePasses(max_steps, AfterForces::Kick, [&](long) {
      out.next = beginStep(lowestDrifted());
      return !out.next->serial();
    });
    out.steps = schedule_.completedSteps();
    const std::size_t chunks = list_.chunkCount();
    long thrown_away = 0;
    if (out.steps < max_steps) {
      for (std::size_t c = 0; c < chunks; ++c) {
        if (!schedule_.ranAfterClosedGate(c)) continue;
        // an even chunk's task adds to the loads of chunks c and c + 1 alone
        std::fill(load_.begin() + list_.chunkBegin(c), load_.begin() + list_.chunkBegin(std::min(c + 2, chunks)),
                  Lanes8{});
        NearState& near = near_state_[c];
        thrown_away += near.refreshed;
        near.travel = near.travel_before;
        near.refresh = near.refresh_before;
      }
      out.drifted = lowestDrifted();
    } else {
      out.next.reset();  // the last gate's step has run
    }
    schedule_.finishSteps();
    countRefreshes(thrown_away);
  }
  steps_ += out.steps;
  time_ = steps_ * spec_.dt;
  return out;
}

std::size_t Simulation::nearPairCount() const {
  std::size_t n = 0;
  for (std::size_t c = 0; c < list_.chunkCount(); ++c)
    for (std::size_t i0 = list_.chunkBegin(c); i0 < list_.chunkBegin(c + 1); i0 += kOwnerBlock)
      n += near_end_[i0] - list_.begin(i0);
  return n;
}

double Simulation::kineticEnergy() const {
  double e = 0.0;  // serial: the same sum for any thread count
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (!active_[i] || p_.fixed[i]) continue;
    const double v2 = p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i] + p_.vz[i] * p_.vz[i];
    const double w2 = p_.wx[i] * p_.wx[i] + p_.wy[i] * p_.wy[i] + p_.wz[i] * p_.wz[i];
    e += 0.5 * p_.mass[i] * v2 + 0.5 * w2 / p_.inv_inertia[i];
  }
  return e;
}

double Simulation::elasticEnergy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (!active_[i] || p_.fixed[i]) continue;
    forEachContactOf(i, [&](const Touch& c) { e += 0.5 * spec_.contact.stiffness * c.overlap * c.overlap; });
  }
  return e;
}

std::size_t Simulation::contactCount() const {
  std::size_t count = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (!active_[i] || p_.fixed[i]) continue;
    forEachContactOf(i, [&](const Touch&) { ++count; });
  }
  return count;
}

ContactList Simulation::contacts() const {
  ContactList out;
  contacts(out);
  return out;
}

void Simulation::contacts(ContactList& out) const {
  out.clear();
  // every contact is a listed pair or one sphere's contact with the base: no regrowth
  out.reserve(list_.pairCount() + p_.size());
  forEachContactBatch([&](const ContactSample* first, std::size_t count) { out.insert(out.end(), first, first + count); });
}

void Simulation::forEachContactBatch(const ContactBatchVisitor& visit) const {
  contactsOfChunks(0, list_.chunkCount(), contacts_scratch_, contact_batch_, visit);
}

void Simulation::contactsByChunk(std::vector<ContactList>& lists) const {
  const std::size_t chunks = list_.chunkCount();
  lists.resize(chunks);
  const int nt = omp_get_max_threads();
  if (chunk_contacts_scratch_.size() < static_cast<std::size_t>(nt)) chunk_contacts_scratch_.resize(nt);
  // each thread the chunks of its home run in the force passes, whose particles are
  // in its cache already
  const bool homes = schedule_.threads() == nt && schedule_.homeEnd(nt - 1) == chunks;
#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num(), here = omp_get_num_threads();
    const bool own_run = homes && here == nt;
    const std::size_t c0 = own_run ? schedule_.homeBegin(t) : chunks * t / here,
                      c1 = own_run ? schedule_.homeEnd(t) : chunks * (t + 1) / here;
    for (std::size_t c = c0; c < c1; ++c)
      contactsOfChunks(c, c + 1, chunk_contacts_scratch_[t], lists[c], {});  // the whole chunk into its list
  }
}

void Simulation::contactsOfChunks(std::size_t c0, std::size_t c1, ForceScratch& scratch, ContactList& out,
                                  const ContactBatchVisitor& visit) const {
  out.clear();
  const Domain& d = spec_.domain;
  // r_c = r_j + R_j n with n = (r_i - r_j)/|r_i - r_j| = -n_ij (paper Sec. II)
  auto add = [&](const Vec3& ri, const Vec3& on_j, const Vec3& n_ij, double R_j, const Vec3& force) {
    Vec3 point = on_j - R_j * n_ij;
    point.x = d.wrapX(point.x);
    point.z = d.wrapZ(point.z);
    out.push_back(ContactSample{point, force, ri - on_j});
  };
  auto flush = [&] {  // with no visitor, out keeps them all
    if (!visit) return;
    if (!out.empty()) visit(out.data(), out.size());
    out.clear();
  };
  const bool near_pairs_hold =
      std::none_of(near_state_.begin(), near_state_.end(), [](const NearState& n) { return n.refresh != 0; });
  if (!near_pairs_hold) {
    // right after a rebuild, before any force pass: every listed pair, one at a time
    for (std::size_t i = list_.chunkBegin(c0); i < list_.chunkBegin(c1); ++i) {
      if (!active_[i] || p_.fixed[i]) continue;
      const Vec3 ri = p_.position(i);
      forEachContactOf(i, [&](const Touch& c) { add(ri, c.point_on_j, c.n_ij, c.R_j, forceOn(i, c).force_on_i); });
      if (out.size() >= 4 * kOwnerBlock) flush();
    }
    flush();
    return;
  }
  // The near pairs of the last force pass hold every pair that touches now: the
  // positions have not moved since. Tested and put through the law a block at a time,
  // as in the force pass (with the present, full-step velocities); the contacts come
  // in the same order as above, each owner's pairs and then its base contact.
  ContactBlock& q = scratch.block;
  std::vector<std::uint32_t>& slot = scratch.slot;
  const double* R = p_.radius.data();
  for (std::size_t c = c0; c < c1; ++c)
    for (std::size_t i0 = list_.chunkBegin(c); i0 < list_.chunkBegin(c + 1); i0 += kOwnerBlock) {
      const std::size_t i1 = std::min(i0 + kOwnerBlock, list_.chunkBegin(c + 1));
      const std::size_t b = list_.begin(i0), e = near_end_[i0];
      q.reserve(e - b);  // room for every near pair: the compaction writes before it knows
      if (slot.size() < e - b) slot.resize(e - b);
      q.size = touchingNearPairs(p_.x.data(), p_.y.data(), p_.z.data(), R, d.x_length, d.z_length, near_i_.data(),
                                 near_j_.data(), b, e, q.dx.data(), q.dy.data(), q.dz.data(), q.r2.data(),
                                 slot.data());
      gatherKinematics(BlockPairs{slot.data(), near_i_.data(), near_j_.data(), near_gamma_.data()}, R, motion_.data(),
                       q);
      applyContactLaw(coefficients_, q);
      std::size_t h = 0;
      for (std::size_t i = i0; i < i1; ++i) {
        const Vec3 ri = p_.position(i);
        for (; h < q.size && static_cast<std::size_t>(near_i_[slot[h]]) == i; ++h) {
          const Vec3 sep{q.dx[h], q.dy[h], q.dz[h]};
          add(ri, ri + sep, (1.0 / std::sqrt(q.r2[h])) * sep, q.rj[h], Vec3{q.fx[h], q.fy[h], q.fz[h]});
        }
        if (!active_[i] || p_.fixed[i]) continue;
        if (const std::optional<Touch> t = baseTouch(i)) add(ri, t->point_on_j, t->n_ij, 0.0, forceOn(i, *t).force_on_i);
      }
      flush();
    }
}

}  // namespace dem
