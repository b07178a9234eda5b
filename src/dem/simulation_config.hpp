// The typed configuration of one ensemble member (doc/DESIGN.md Sec. 2, 4 and 9). io/ turns
// JSON into it; validate() checks every range once and names the offending key.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

#include "dem/contact_law.hpp"

namespace dem {

enum class SystemKind { Bin, Incline };

struct ParticleConfig {
  int count = 10000;
  double diameter_min = 0.9, diameter_max = 1.1;  // uniform in [min, max]
  double density = 1.0;
};

struct BinConfig {
  double width = 30.0;        // W, periodic x
  double thickness = 8.0;     // L, periodic z
  double outlet_width = 8.0;  // D_o (0 closes the outlet)
  double reinsert_min_height = 1.0, reinsert_max_height = 6.0;  // above the free surface
  double exit_depth = 2.0;    // below the base: the particle has left
};

struct InclineConfig {
  double length = 15.0;         // periodic x (down-slope)
  double width = 8.0;           // periodic z
  double angle_deg = 22.5;      // theta
  double base_thickness = 1.2;  // slice of the random close packing
  std::uint64_t base_seed = 1;  // the bumpy base is the same for every member
};

struct RunConfig {
  double dt = 1e-4;
  long steps = 1000000;
  double gravity = 1.0;
  double skin = 0.2;
  double fill_spacing = 1.25;        // lattice spacing of the initial loose fill
  double sample_start_time = 50.0;   // steady state from here (doc/DESIGN.md Sec. 9)
  int sample_interval_steps = 100;   // t = 0.01
  int timeseries_interval_steps = 1000;
  int frame_interval_steps = 0;      // 0: no particle frames
  // A member branched from a steady state adds this Gaussian noise (per velocity
  // component, units sqrt(g d)) so that members of one state decorrelate.
  double branch_velocity_noise = 1e-3;
};

// The steadiness criterion (cg/steadiness.hpp): a series is steady over a window
// when |drift rate| <= max_drift_rate + significance * its standard error.
struct SteadyConfig {
  double window = 50.0;          // trailing window a spin-up is judged on, time units
  double max_drift_rate = 2e-4;  // relative change per unit time (2e-4: 2 % per 100)
  double significance = 3.0;     // standard errors allowed beyond the limit
  double check_interval = 10.0;  // a spin-up is judged this often, time units
  // The remaining approach (cg/approach.hpp), fitted over approach_windows trailing
  // windows: steady also needs gap <= max_remaining + remaining_significance * se (0: not
  // judged; then remaining_significance may be left out). Its k is stated apart: the gap's
  // se is large early in a spin-up, and at 3 se a gap of several per cent passes
  // (doc/DESIGN.md Sec. 9).
  double max_remaining = 0.0;
  double remaining_significance = 1.0;
  double approach_windows = 4.0;
  // A spin-up not steady this many windows after its start has its flow scaled once to
  // the asymptote its mean speed's approach heads to, and is judged afresh from there
  // (cg/steadiness.hpp, SpinUpMonitor; 0: never).
  double extrapolate_at = 0.0;
};

struct CoarseGrainConfig {
  double width = 1.0;         // w (Heaviside box)
  double spacing = 1.0;       // grid spacing of box centres
  double y_max = 50.0;        // top of the grid
  double profile_bin = 0.05;  // n(y) histogram
};

struct SimulationConfig {
  SystemKind system = SystemKind::Bin;
  ParticleConfig particles;
  ContactParameters contact;
  BinConfig bin;
  InclineConfig incline;
  RunConfig run;
  SteadyConfig steady;
  CoarseGrainConfig coarse_grain;
};

// A config value outside its allowed range.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws ConfigError "KEY = VALUE is out of range: allowed RANGE (why)".
void validate(const SimulationConfig& config);

// Effective mass of the smallest pair, which has the shortest contact.
double smallestPairMass(const SimulationConfig& config);

}  // namespace dem
