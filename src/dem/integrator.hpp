// Velocity Verlet over the neighbour list's chunks (dem/verlet.hpp per sphere): each
// sphere's motion (v, w) and load (f, T) as one line each (dem/lanes8.hpp), its centre
// and radius as one line (dem/centre.hpp), its mask (1: active and free), and per chunk
// what its last drift saw, the lowest mobile centre and the largest speed relative to
// the chunk's frame (the mean velocity of its mobile spheres when the list was built:
// a fast layer that moves as a whole closes no gap). The particles' position, velocity,
// force and torque arrays are the copy for the outside (publish()).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/lanes8.hpp"
#include "dem/neighbour_list.hpp"
#include "dem/particles.hpp"
#include "dem/verlet.hpp"

namespace dem {

class Integrator {
 public:
  Integrator(double dt, Vec3 gravity) : constants_{dt, gravity} {}

  // The centres, motion and load from the particles' arrays, and back.
  void pull(const Particles& p);
  void publish(Particles& p) const;
  // After a list build: the masks; per chunk no speed yet, its lowest mobile centre,
  // its frame and the frames' spread over its pairs.
  void startList(const NeighbourList& list, const Particles& p, const std::vector<std::uint8_t>& active);

  // Chunk c's first half kick and drift: v += (dt/2) (f/m + g), f = 0, r += dt v.
  void kickAndDrift(Particles& p, const NeighbourList& list, std::size_t c);
  // Chunk c once its forces are complete: the second half kick; with drift_ahead, the
  // next step's first half kick and drift too.
  void finish(Particles& p, const NeighbourList& list, std::size_t c, bool drift_ahead);

  // Particle i has left: at rest, no load, masked, its centre's line at y.
  void park(std::size_t i, double y) {
    motion_[i] = Lanes8{};
    load_[i] = Lanes8{};
    mobile_[i] = 0.0;
    centre_[i].y = y;
  }
  // The loads of spheres [b, e) zeroed, as a drift leaves them.
  void clearLoads(std::size_t b, std::size_t e);

  const Lanes8* motion() const { return motion_.data(); }
  const Centre* centres() const { return centre_.data(); }
  Lanes8* load() { return load_.data(); }
  double chunkSpeedSq(std::size_t c) const { return chunk_speed_sq_[c]; }  // in the chunk's frame
  // The largest speed of the frame of a sphere a pair of chunk c joins to relative to
  // chunk c's frame (a fixed sphere's frame is rest); over the chunks.
  double frameSpread(std::size_t c) const { return chunk_frame_spread_[c]; }
  double frameSpread() const { return frame_spread_; }
  double chunkLowest(std::size_t c) const { return chunk_lowest_[c]; }
  // Over the chunks, of the last drift (or the build after it).
  double largestSpeedSq() const;
  double lowestCentre() const;

 private:
  VerletArrays arrays(Particles& p);
  VerletConstants constants_;
  std::vector<Lanes8> motion_, load_;
  std::vector<double> mobile_;
  std::vector<Centre> centre_;
  std::vector<double> chunk_speed_sq_, chunk_lowest_;
  std::vector<Vec3> chunk_frame_;
  std::vector<double> chunk_frame_spread_;
  double frame_spread_ = 0.0;
};

}  // namespace dem
