// The DEM time loop: velocity Verlet for translation and rotation (paper Sec. II),
//   v += (dt/2) f/m,  w += (dt/2) T/I       first half kick   } one pass
//   r += dt v                               drift             }
//   outlet, re-insertion, neighbour list    bookkeeping
//   f, T = forces(r, v, w)                  contact law + walls + gravity: each pair once
//   v += (dt/2) f/m,  w += (dt/2) T/I       second half kick, in the force pass as soon
//                                           as a sphere's sum is complete
// Within one advance(n), the first half kick and drift of a step run in the force pass
// of the step before, with the same bits. The damping forces use the half-step
// velocities, as is usual for DEM. The list, and the near pairs the force pass tests
// between refreshes, expire by a bound on how far any sphere can have moved: the sum
// of dt times the largest speed of each drift.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "dem/chunk_schedule.hpp"
#include "dem/contact_block.hpp"
#include "dem/contact_law.hpp"
#include "dem/contact_sample.hpp"
#include "dem/domain.hpp"
#include "dem/flat_base.hpp"
#include "dem/free_surface.hpp"
#include "dem/lanes8.hpp"
#include "dem/neighbour_list.hpp"
#include "dem/particles.hpp"
#include "dem/reinsertion.hpp"
#include "dem/verlet.hpp"

namespace dem {

struct SystemSpec {
  Domain domain;
  Vec3 gravity{0.0, -1.0, 0.0};
  ContactParameters contact;
  std::optional<FlatBase> base;                 // the bin's base, or the incline's safety floor
  std::optional<ReinsertionParameters> outlet;  // bin only: exits are re-inserted
  FreeSurfaceDefinition free_surface;
  double dt = 1e-4;
  double skin = 0.2;       // Verlet-list skin
  // Gap below which a listed pair is tested every step (Simulation's near pairs): a
  // speed setting only, no result depends on it; 0 tests every listed pair every step.
  double near_skin = 0.02;
  std::uint64_t seed = 0;  // keys the re-insertion stream
  int rebuild_delay_steps = 100;  // at most this long before a pending exit is re-inserted
};

// Wall-clock seconds per phase of the loop, for the manifest and the benchmark.
// integrate: first half kick and drift; forces: pairs, walls and the second half
// kick fused with them.
struct PhaseTimers {
  double neighbour = 0.0, forces = 0.0, integrate = 0.0, outlet = 0.0;
};

// Everything a run needs to continue bit for bit (issue: checkpoints). Taken only
// right after a neighbour-list rebuild (justRebuilt()), when the positions are
// wrapped, no exit is pending and the list follows from the positions alone.
struct SimulationState {
  Particles particles;
  std::vector<std::uint8_t> active;
  double time = 0.0;
  long steps = 0;
  double discharged_mass = 0.0;
  long reinsertions = 0;
  long reinsertion_attempts = 0;
  long rebuilds = 0;
};

class Simulation {
 public:
  Simulation(SystemSpec spec, Particles particles);
  // Continues from a state taken by state(); throws if it was not taken right after
  // a rebuild.
  Simulation(SystemSpec spec, SimulationState state);

  // True when the last step rebuilt the neighbour list and no exit waits for
  // re-insertion: a checkpoint may be taken.
  bool justRebuilt() const { return steps_since_build_ == 0 && pending_.empty(); }
  SimulationState state() const;

  void step();
  // `steps` steps with no look at the state in between: the same result as as many
  // calls of step(), bit for bit, faster (one pass over the particles fewer per step).
  void advance(long steps);

  double time() const { return time_; }
  long stepCount() const { return steps_; }
  const SystemSpec& spec() const { return spec_; }
  const Particles& particles() const { return p_; }
  const std::vector<std::uint8_t>& active() const { return active_; }
  double dischargedMass() const { return discharged_mass_; }
  long reinsertionCount() const { return reinsertions_; }
  long rebuildCount() const { return rebuilds_; }
  // Near-pair refreshes, in passes (a pass that refreshes a fraction of the chunks
  // counts that fraction), for the benchmark.
  double nearRefreshCount() const { return near_refreshes_; }
  std::size_t nearPairCount() const;                         // at the last refresh
  double freeSurface() const;
  double kineticEnergy() const;    // translational + rotational, mobile particles
  double elasticEnergy() const;    // sum of k_n delta^2 / 2 over contacts
  std::size_t contactCount() const;  // touching pairs + wall contacts
  ContactList contacts() const;      // each pair once, wall contacts included
  void contacts(ContactList& out) const;  // the same into out, its capacity kept
  // The same contacts in the same order, handed over a few hundred at a time
  // (visit(first, count)) from a buffer kept in cache: a caller that bins them as
  // they come never writes or reads back a list of the whole state.
  using ContactBatchVisitor = std::function<void(const ContactSample*, std::size_t)>;
  void forEachContactBatch(const ContactBatchVisitor& visit) const;
  // The same contacts, those of chunk c's owners (NeighbourList) in lists[c], in
  // parallel over the chunks (lists resized to chunkCount(), capacities kept): in
  // chunk order they are contacts(), for any thread count.
  void contactsByChunk(std::vector<ContactList>& lists) const;
  const PhaseTimers& timers() const { return timers_; }
  const NeighbourList& neighbourList() const { return list_; }  // for diagnostics
  const ChunkSchedule& chunkSchedule() const { return schedule_; }

 private:
  // What the drift pass learns on the way: the lowest mobile centre (an exit needs
  // handling only below the outlet's depth). The largest speeds, per chunk, go to
  // chunk_speed_sq_.
  struct DriftSummary {
    double lowest_y = 0.0;
  };
  // What a step's bookkeeping finds before its force pass: the list has expired, an
  // exit needs handling, a re-insertion is due. Any of them needs the serial path.
  struct StepNeeds {
    bool list_expired = false, exit = false, reinsertion_due = false;
    bool serial() const { return list_expired || exit || reinsertion_due; }
  };
  // What a run of steps did: the steps it completed; when a gate closed, the drift
  // summary and the bookkeeping of the step it closed on.
  struct StepRun {
    long steps = 0;
    std::optional<DriftSummary> drifted;
    std::optional<StepNeeds> next;
  };
  // One step; the first half kick and drift are done already when `drifted` holds
  // their summary. drift_next: do those of the next step in this one's force pass and
  // return their summary.
  std::optional<DriftSummary> step(std::optional<DriftSummary> drifted, bool drift_next);
  // A step in two halves: the bookkeeping (travel of the list, the outlet, the
  // re-insertions due), then what it needs, the force pass and the clock.
  StepNeeds beginStep(const DriftSummary& drifted);
  std::optional<DriftSummary> finishStep(const StepNeeds& needs, bool drift_next);
  bool reinsertionDue() const;
  // Steps that need nothing serial, up to max_steps, in one parallel region.
  StepRun runSteps(long max_steps);
  VerletArrays verletArrays();
  DriftSummary kickAndDrift();
  enum class AfterForces { Nothing, Kick, KickAndDriftAhead };
  // Pairs and walls, then what `after` says; returns the drift's summary if it drifted.
  std::optional<DriftSummary> computeForces(AfterForces after);
  struct ForceScratch;
  // The pairs of chunk c's owners (in_step: a step's pass, which adds its drift to the
  // near pairs' travel); and the task of chunk c in a force pass, those and for an odd
  // chunk what `after` says.
  void chunkForces(std::size_t c, bool in_step, ForceScratch& scratch);
  void chunkTask(std::size_t c, AfterForces after, ForceScratch& scratch);
  DriftSummary lowestDrifted() const;  // over chunk_lowest_: the last drift, in a pass or serial
  // The force passes of up to `steps` steps as one parallel region (ChunkSchedule):
  // each step's odd chunks end with KickAndDriftAhead, the last step's with `last`;
  // gate(k) as in ChunkSchedule::workSteps.
  template <typename Gate>
  void forcePasses(long steps, AfterForces last, Gate&& gate);
  void countRefreshes(long thrown_away);
  void handleOutlet();
  void rebuild();
  void initialise(bool compute_forces);
  // motion_ and load_ from the particles' arrays, and back (after each step or
  // advance, and around the reordering of a rebuild)
  void pullMotion();
  void publishMotion();
  // A touching pair owned by i (slot k, neighbour j) or the base (slot = j = -1).
  struct Touch {
    long slot, j;
    Vec3 n_ij;
    double overlap;
    Vec3 point_on_j;  // r_j in i's periodic frame, or the base point
    double R_j;       // 0 for the base
    double gamma_n;
  };
  // The diagnostics' view of the contacts (energies, contact lists); the force pass
  // has its own branch-free loop.
  template <typename Visit>
  void forEachContactOf(std::size_t i, Visit&& visit) const;
  [[gnu::always_inline]] inline PairForce forceOn(std::size_t i, const Touch& contact) const;
  // i's contact with the base, if it touches it (slot = j = -1).
  [[gnu::always_inline]] inline std::optional<Touch> baseTouch(std::size_t i) const;

  SystemSpec spec_;
  ContactCoefficients coefficients_;
  Particles p_;
  std::vector<std::uint8_t> active_;
  std::vector<double> mobile_;  // 1: active and not fixed, 0: otherwise (VerletArrays)
  // Each sphere's (v, w) and (f, T) as one line each (dem/lanes8.hpp), what the steps
  // work on; p_'s velocity, force and torque arrays are their copy for the outside,
  // made at the end of each step() and advance().
  std::vector<Lanes8> motion_, load_;
  NeighbourList list_;
  std::vector<double> pair_damping_;           // gamma_n per list slot, set at each build
  // Near pairs: the listed pairs whose gap was below spec_.near_skin when last
  // refreshed, as (i, j, gamma_n); the force pass tests those alone until the spheres
  // may have closed that gap. Kept per block of owners, in place from the block's
  // first list slot: [begin(i0), near_end_[i0]) for the block that starts at owner i0.
  std::vector<std::int32_t> near_i_, near_j_;
  std::vector<double> near_gamma_;
  std::vector<std::uint32_t> near_end_;
  // Per chunk of the list: refresh its near pairs in its next pass; the sum of dt
  // times the larger largest speed of chunks c and c + 1 since its refresh. Written by
  // the chunk's task, so a cache line of its own: no false sharing between threads.
  struct alignas(64) NearState {
    double travel = 0.0;
    std::uint8_t refresh = 1;
    // as they were before the chunk's last pass, and whether that pass refreshed: a
    // pass run ahead of a closed gate is undone
    double travel_before = 0.0;
    std::uint8_t refresh_before = 1;
    std::uint8_t refreshed = 0;
  };
  std::vector<NearState> near_state_;
  // Per chunk: its largest squared speed and lowest mobile centre in the last drift
  // (or the rebuild after it).
  std::vector<double> chunk_speed_sq_, chunk_lowest_;
  double largest_mobile_radius_ = 0.0;  // a chunk whose lowest centre is this far above the base misses it
  double list_travel_ = 0.0;  // sum of dt times the largest speed since the list's build
  double near_refreshes_ = 0.0;  // in passes: a pass refreshing every chunk counts 1
  std::vector<std::size_t> chunk_cost_;  // prefix sums of each chunk's counted work
  ChunkSchedule schedule_;               // which thread runs which chunk of a pass
  // Each thread's scratch of the force pass, kept from step to step: the touching
  // pairs of the current block of owners (their place among the near pairs) and
  // their geometry, kinematics and forces.
  struct alignas(64) ForceScratch {  // a cache line of its own per thread: no false sharing
    std::vector<std::uint32_t> slot;
    ContactBlock block;
    long refreshes = 0;  // chunks whose near pairs it refreshed, this pass or run
  };
  std::vector<ForceScratch> scratch_;
  // contacts()'s work on the owners of chunks [c0, c1) into out (cleared first),
  // handed to visit a batch at a time when there is one (out then a buffer)
  void contactsOfChunks(std::size_t c0, std::size_t c1, ForceScratch& scratch, ContactList& out,
                        const ContactBatchVisitor& visit) const;
  // contacts()'s scratch, kept from sample to sample (so contacts() is not for
  // concurrent calls on one Simulation)
  mutable ForceScratch contacts_scratch_;
  mutable ContactList contact_batch_;
  mutable std::vector<ForceScratch> chunk_contacts_scratch_;  // contactsByChunk's, one per thread
  std::vector<std::size_t> pending_;  // exited, waiting for re-insertion
  double time_ = 0.0;
  long steps_ = 0;
  long steps_since_build_ = 0;
  long rebuilds_ = 0;
  double discharged_mass_ = 0.0;
  long reinsertions_ = 0;
  long reinsertion_attempts_ = 0;  // keys the re-insertion random stream
  double waiting_since_ = -1.0;    // time the oldest pending exit began to wait
  PhaseTimers timers_;
};

}  // namespace dem
