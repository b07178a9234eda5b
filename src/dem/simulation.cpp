#include "dem/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dem/branching.hpp"
#include "dem/simd_path.hpp"
#include "dem/spatial_order.hpp"

namespace dem {
namespace {

// Parking place of a particle that has left: far below everything, inactive.
constexpr double kParkedHeight = -1.0e6;
// Cell of the spatial order: about one list cut-off (2 R_max + skin), so a particle's
// neighbours lie in the cells next to its own.
constexpr double kSortCellSize = 1.3;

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

SystemSpec withDefaults(SystemSpec s) {
  if (s.contact.damping_model == DampingModel::MeanPair && s.contact.mean_pair_mass <= 0.0)
    s.contact.mean_pair_mass = 0.5 * M_PI / 6.0;  // two spheres of d = rho = 1
  return s;
}

}  // namespace

Simulation::Simulation(SystemSpec spec, Particles particles)
    : spec_(withDefaults(std::move(spec))),
      p_(std::move(particles)),
      active_(p_.size(), 1),
      integrator_(spec_.dt, spec_.gravity),
      forces_(spec_.contact, spec_.domain, spec_.base, spec_.near_skin) {
  initialise(/*compute_forces=*/true);
}

Simulation::Simulation(SystemSpec spec, SimulationState state)
    : spec_(withDefaults(std::move(spec))),
      p_(std::move(state.particles)),
      active_(std::move(state.active)),
      integrator_(spec_.dt, spec_.gravity),
      forces_(spec_.contact, spec_.domain, spec_.base, spec_.near_skin) {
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
  simdPath();  // the kernels' path settled (GR_SIMD read) before the first pass
  if (compute_forces)
    for (auto* f : {&p_.fx, &p_.fy, &p_.fz, &p_.tx, &p_.ty, &p_.tz}) std::fill(f->begin(), f->end(), 0.0);
  integrator_.pull(p_);
  rebuild();
  if (compute_forces) computeForces(AfterForces::Nothing);
  integrator_.publish(p_);
}

SimulationState Simulation::state() const {
  if (!justRebuilt()) throw std::logic_error("Simulation::state() is only exact right after a rebuild");
  return SimulationState{p_, active_, time_, steps_, discharged_mass_, reinsertions_, reinsertion_attempts_, rebuilds_};
}

void Simulation::advance(long steps) {
  // Velocity Verlet, phase by phase (the header). Between two steps of one call nobody
  // looks, so a step's force pass also does the next step's first half kick and drift,
  // while its particles are in cache; and the steps that need no exit handled and no
  // rebuild run as one run of steps (runSteps), one parallel region over many passes.
  std::optional<DriftSummary> drifted;  // this step's first half kick and drift are done
  StepNeeds checked;                    // its bookkeeping, when a closed gate checked it
  bool was_checked = false;
  for (long done = 0; done < steps;) {
    if (!drifted) drifted = firstHalfKickAndDrift();
    const StepNeeds needs = was_checked ? checked : checkBookkeeping(*drifted);
    was_checked = false;
    if (needs.serial() || done + 1 == steps) {
      // outlet, re-insertion, rebuild; forces; second half kick (and the next first)
      drifted = bookkeepingAndForces(needs, /*drift_next=*/done + 1 < steps);
      ++done;
      continue;
    }
    // forces and both kicks of the steps that need no bookkeeping, up to a closed gate
    const StepRun run = runSteps(steps - done);
    done += run.steps;
    drifted = run.drifted;
    if (run.next) checked = *run.next, was_checked = true;
  }
  integrator_.publish(p_);
}

void Simulation::step() {
  step(std::nullopt, /*drift_next=*/false);
  integrator_.publish(p_);
}

std::optional<Simulation::DriftSummary> Simulation::step(std::optional<DriftSummary> drifted, bool drift_next) {
  if (!drifted) drifted = firstHalfKickAndDrift();
  return bookkeepingAndForces(checkBookkeeping(*drifted), drift_next);
}

Simulation::DriftSummary Simulation::firstHalfKickAndDrift() {
  ScopedTimer t(timers_.integrate);
  const int nt = omp_get_max_threads();
  schedule_.start(chunk_cost_, nt);
#pragma omp parallel num_threads(nt)
  {
    // the particles of this thread's home run of chunks, as in the force pass: they
    // stay in its cache (with fewer threads than planned, each takes several runs)
    const int here = omp_get_num_threads();
    for (int u = omp_get_thread_num(); u < nt; u += here)
      for (std::size_t c = schedule_.homeBegin(u); c < schedule_.homeEnd(u); ++c)
        integrator_.kickAndDrift(p_, list_, c);
  }
  return lowestDrifted();
}

// Relative to its chunk's frame no sphere has moved further than the sum of dt times
// the largest speed of each drift since the list was built, and a pair's two frames
// part at most at the frames' spread, so no pair has closed more than twice that sum
// plus the spread times the time: the list holds while that stays below the skin (the
// margin covers the rounding of the positions). The same per chunk for its near pairs
// (NearPairs::beginPass).
Simulation::StepNeeds Simulation::checkBookkeeping(const DriftSummary& drifted) {
  list_travel_ += spec_.dt * std::sqrt(integrator_.largestSpeedSq());
  ++steps_since_build_;
  const double parting = integrator_.frameSpread() * spec_.dt * static_cast<double>(steps_since_build_);
  StepNeeds needs;
  needs.list_expired = 2.0 * list_travel_ + parting + 1e-9 >= spec_.skin;
  needs.exit = spec_.outlet && spec_.base && drifted.lowest_y < spec_.base->height - spec_.outlet->exit_depth;
  needs.reinsertion_due = reinsertionDue();
  return needs;
}

bool Simulation::reinsertionDue() const {
  return !pending_.empty() && steps_since_build_ >= spec_.rebuild_delay_steps;
}

std::optional<Simulation::DriftSummary> Simulation::bookkeepingAndForces(const StepNeeds& needs, bool drift_next) {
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

void Simulation::handleOutlet() {
  if (!spec_.outlet || !spec_.base) return;
  const double exit_y = spec_.base->height - spec_.outlet->exit_depth;
  const Centre* at = integrator_.centres();  // the positions of the last drift
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (!active_[i] || p_.fixed[i] || at[i].y >= exit_y) continue;
    discharged_mass_ += p_.mass[i];
    active_[i] = 0;
    p_.y[i] = kParkedHeight;
    integrator_.park(i, kParkedHeight);
    pending_.push_back(i);
  }
}

void Simulation::rebuild() {
  integrator_.publish(p_);  // the particles' arrays as the last drift left them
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
  const std::vector<std::size_t> order = spatialOrder(p_, active_, d, kSortCellSize);
  reorder(order, p_, active_);
  integrator_.pull(p_);
  if (!pending_.empty()) {
    std::vector<std::size_t> new_index(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) new_index[order[k]] = k;
    for (std::size_t& i : pending_) i = new_index[i];
  }
  list_.build(p_, active_, d, spec_.skin);
  integrator_.startList(list_, p_, active_);
  forces_.startList(list_, p_, active_);
  list_travel_ = 0.0;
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

PassSpheres Simulation::spheres(Lanes8* load) const {
  return PassSpheres{p_, active_.data(), integrator_.motion(), integrator_.centres(), load};
}

// A sphere's sum is complete once its own chunk and the one before have run: the
// task of odd chunk c then gives the second half kick to chunks c and c + 1 (and
// chunk 1's task to chunk 0), which no task still running reads; and
// (KickAndDriftAhead) the next step's first half kick and drift.
void Simulation::chunkTask(std::size_t c, AfterForces after, int t) {
  std::optional<double> travel;  // in a step: how far the chunk's near pairs may have closed
  if (after != AfterForces::Nothing) {
    const std::size_t chunks = list_.chunkCount();
    const double s2 =
        std::max(integrator_.chunkSpeedSq(c), c + 1 < chunks ? integrator_.chunkSpeedSq(c + 1) : 0.0);
    travel = spec_.dt * (std::sqrt(s2) + 0.5 * integrator_.frameSpread(c));  // closing: twice the travel
  }
  forces_.chunk(c, list_, spheres(integrator_.load()), travel, integrator_.chunkLowest(c), t);
  if (c % 2 == 0 || after == AfterForces::Nothing) return;
  const bool ahead = after == AfterForces::KickAndDriftAhead;
  if (c == 1) integrator_.finish(p_, list_, 0, ahead);
  integrator_.finish(p_, list_, c, ahead);
  if (c + 1 < list_.chunkCount()) integrator_.finish(p_, list_, c + 1, ahead);
}

// One force pass. Chunks of one parity touch disjoint spheres, and an odd chunk runs
// only after the even ones beside it (ChunkSchedule): which thread runs each changes
// nothing in the result.
template <typename Gate>
void Simulation::forcePasses(long steps, AfterForces last, Gate&& gate) {
  const int nt = omp_get_max_threads();
  forces_.startPasses(nt);
  schedule_.startSteps(chunk_cost_, nt, steps);
#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num();
    schedule_.workSteps(
        t, omp_get_num_threads(),
        [&](std::size_t c, long k) { chunkTask(c, k + 1 < steps ? AfterForces::KickAndDriftAhead : last, t); },
        gate);
  }
}

std::optional<Simulation::DriftSummary> Simulation::computeForces(AfterForces after) {
  forcePasses(1, after, [](long) { return true; });  // one step: no gate is asked
  schedule_.finishSteps();
  forces_.endPasses(0);
  if (after != AfterForces::KickAndDriftAhead) return std::nullopt;
  return lowestDrifted();
}

// Steps whose bookkeeping needs nothing serial, as one parallel region: the first
// (checked by the caller) and as many after it as their gates let through, up to
// max_steps. Each step's gate (checkBookkeeping) is checked by the thread that finishes
// the step before; a gate that closes ends the run, and the even chunks that ran ahead
// of it are undone: their loads are zeroed again (the drift before had zeroed every
// load) and their near pairs' state put back (NearPairs::undo). The step with the
// closed gate is then run serially by the caller, with the bookkeeping its gate did.
Simulation::StepRun Simulation::runSteps(long max_steps) {
  StepRun out;
  {
    ScopedTimer timer(timers_.forces);
    forcePasses(max_steps, AfterForces::Kick, [&](long) {
      out.next = checkBookkeeping(lowestDrifted());
      return !out.next->serial();
    });
    out.steps = schedule_.completedSteps();
    const std::size_t chunks = list_.chunkCount();
    long thrown_away = 0;
    if (out.steps < max_steps) {
      for (std::size_t c = 0; c < chunks; ++c) {
        if (!schedule_.ranAfterClosedGate(c)) continue;
        // an even chunk's task adds to the loads of chunks c and c + 1 alone
        integrator_.clearLoads(list_.chunkBegin(c), list_.chunkBegin(std::min(c + 2, chunks)));
        thrown_away += forces_.nearPairs().undo(c) ? 1 : 0;
      }
      out.drifted = lowestDrifted();
    } else {
      out.next.reset();  // the last gate's step has run
    }
    schedule_.finishSteps();
    forces_.endPasses(thrown_away);
  }
  steps_ += out.steps;
  time_ = steps_ * spec_.dt;
  return out;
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

std::size_t Simulation::contactCount() const { return forces_.contactCount(list_, spheres(nullptr)); }

void Simulation::contactsByChunk(std::vector<ContactList>& lists) const {
  forces_.contactsByChunk(list_, spheres(nullptr), schedule_, lists);
}

void Simulation::scaleFlow(double factor) {
  integrator_.publish(p_);  // the integrator holds the motion between steps
  scaleVelocities(p_, active_, factor);
  integrator_.pull(p_);
}

}  // namespace dem
