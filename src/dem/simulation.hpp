// The DEM time loop: velocity Verlet for translation and rotation (paper Sec. II),
//   v += (dt/2) f/m,  w += (dt/2) T/I       first half kick   } one pass (Integrator)
//   r += dt v                               drift             }
//   outlet, re-insertion, neighbour list    bookkeeping, when due
//   f, T = forces(r, v, w)                  contact law + walls + gravity: each pair once
//                                           (ForcePass, with its NearPairs)
//   v += (dt/2) f/m,  w += (dt/2) T/I       second half kick (Integrator), in the force
//                                           pass as soon as a sphere's sum is complete
// Within one advance(n), the first half kick and drift of a step run in the force pass
// of the step before, with the same bits. The damping forces use the half-step
// velocities, as is usual for DEM. The list, and the near pairs the force pass tests
// between refreshes, expire by a bound on how far any sphere can have moved: the sum
// of dt times the largest speed of each drift.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "dem/chunk_schedule.hpp"
#include "dem/contact_law.hpp"
#include "dem/contact_sample.hpp"
#include "dem/domain.hpp"
#include "dem/flat_base.hpp"
#include "dem/force_pass.hpp"
#include "dem/free_surface.hpp"
#include "dem/integrator.hpp"
#include "dem/neighbour_list.hpp"
#include "dem/particles.hpp"
#include "dem/reinsertion.hpp"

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
  // Gap below which a listed pair is tested every step (dem/near_pairs.hpp): a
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

// Everything a run needs to continue bit for bit (a checkpoint). Taken only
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
  // Every mobile particle's velocity and spin times `factor` (a spin-up extrapolated
  // to where its flow is heading: cg::SpinUpMonitor).
  void scaleFlow(double factor);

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
  double nearRefreshCount() const { return forces_.nearPairs().refreshes(); }
  std::size_t nearPairCount() const { return forces_.nearPairCount(list_); }  // at the last refresh
  double freeSurface() const;
  double kineticEnergy() const;    // translational + rotational, mobile particles
  std::size_t contactCount() const;  // touching pairs + wall contacts
  // Every contact, each pair once and wall contacts included, those of chunk c's owners
  // (NeighbourList) in lists[c], made in parallel over the chunks (lists resized to
  // chunkCount(), capacities kept): in chunk order the same list for any thread count.
  void contactsByChunk(std::vector<ContactList>& lists) const;
  const PhaseTimers& timers() const { return timers_; }
  const NeighbourList& neighbourList() const { return list_; }  // for diagnostics
  const ChunkSchedule& chunkSchedule() const { return schedule_; }

 private:
  // What a step's first half kick and drift learn on the way: the lowest mobile centre
  // (an exit needs handling only below the outlet's depth).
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
  // What a force pass does after a chunk's forces are complete: nothing (the forces of
  // a new state), the second half kick, or that and the next step's first half kick
  // and drift.
  enum class AfterForces { Nothing, Kick, KickAndDriftAhead };

  // One step; its first half kick and drift are done already when `drifted` holds
  // their summary. drift_next: do those of the next step in this one's force pass and
  // return their summary.
  std::optional<DriftSummary> step(std::optional<DriftSummary> drifted, bool drift_next);
  // The phases of a step: the first half kick and drift; the bookkeeping's check (the
  // list's travel, the outlet, the re-insertions due); what it found, then the force
  // pass with the second half kick, and the clock.
  DriftSummary firstHalfKickAndDrift();
  StepNeeds checkBookkeeping(const DriftSummary& drifted);
  std::optional<DriftSummary> bookkeepingAndForces(const StepNeeds& needs, bool drift_next);
  bool reinsertionDue() const;
  // Steps that need nothing serial, up to max_steps, in one parallel region.
  StepRun runSteps(long max_steps);
  // One force pass and then what `after` says; returns the drift's summary if it drifted.
  std::optional<DriftSummary> computeForces(AfterForces after);
  // The force passes of up to `steps` steps as one parallel region (ChunkSchedule):
  // each step's odd chunks end with KickAndDriftAhead, the last step's with `last`;
  // gate(k) as in ChunkSchedule::workSteps.
  template <typename Gate>
  void forcePasses(long steps, AfterForces last, Gate&& gate);
  // Chunk c's task in a force pass on thread t: its forces and, for an odd chunk, what
  // `after` says for the chunks whose sums it completes.
  void chunkTask(std::size_t c, AfterForces after, int t);
  PassSpheres spheres(Lanes8* load) const;  // load: null for the diagnostics, which add nothing
  DriftSummary lowestDrifted() const { return DriftSummary{integrator_.lowestCentre()}; }
  void handleOutlet();
  void rebuild();
  void initialise(bool compute_forces);

  SystemSpec spec_;
  Particles p_;
  std::vector<std::uint8_t> active_;
  NeighbourList list_;
  Integrator integrator_;  // velocity Verlet's kicks and drift, chunk by chunk
  ForcePass forces_;       // contact law and walls, with the near-pair cache
  ChunkSchedule schedule_;               // which thread runs which chunk of a pass
  std::vector<std::size_t> chunk_cost_;  // prefix sums of each chunk's counted work
  double list_travel_ = 0.0;  // sum of dt times the largest speed since the list's build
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
