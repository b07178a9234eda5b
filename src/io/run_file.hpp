// The file of one ensemble member, run.h5 (formats agreed for the pipeline):
// root attributes "system", "config", "cg_moment_names"; scalar base_height;
// cg/grid/{x,y,z}, cg/width, cg/samples, cg/sample_volume, cg/moments [nz,ny,nx,K];
// profile/y_edges, profile/counts; flow/{time, discharged_mass, kinetic_energy,
// free_surface, contacts, mean_speed} and flow/{mass_rate, window_start, window_end};
// frames/<k>/{time, position [N,3], velocity [N,3], angular_velocity [N,3], radius,
// reinserted, active, fixed}; final/ the last state in the same layout.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cg/run_sampler.hpp"
#include "dem/simulation.hpp"
#include "io/h5_file.hpp"

namespace io {

// One particle frame, kept in memory until the run is written (and in checkpoints).
struct Frame {
  double time = 0.0;
  std::vector<double> position, velocity, angular_velocity;  // [N, 3]
  std::vector<double> radius;
  std::vector<std::int64_t> reinserted, active, fixed, id;
};

Frame captureFrame(const dem::Simulation& sim);
void writeFrame(H5Writer& file, const std::string& group, const Frame& frame);
Frame readFrame(const H5Reader& file, const std::string& group);

// What a run file holds beyond its frames.
struct RunSummary {
  const cg::MomentAccumulator& moments;
  const cg::HeightHistogram& profile;
  const cg::TimeSeries& series;
  double mass_rate, window_start, window_end;
};

// The whole run: config, coarse-graining sums, profile, time series.
void writeRunSummary(H5Writer& file, const nlohmann::json& config, double base_height, const RunSummary& run);
void writeRunSummary(H5Writer& file, const nlohmann::json& config, double base_height,
                     const cg::RunSampler& sampler);
cg::TimeSeries readTimeSeries(const H5Reader& file);
// The series of runs given in time order (a run and its continuations) joined: a record
// not later than the last one kept is dropped.
cg::TimeSeries readJoinedTimeSeries(const std::vector<std::string>& paths);

// The active particles of a frame, as the engine's particles (mass and inertia from
// the radius and density), to coarse-grain stored frames again.
dem::Particles particlesFromFrame(const Frame& frame, double density);

// XDMF beside the HDF5 file so ParaView/OVITO open the frames as a time series.
std::string xdmfForFrames(const std::string& h5_name, const std::vector<std::string>& groups,
                          const std::vector<double>& times, std::size_t particles);

}  // namespace io
