#include "dem/integrator.hpp"

#include <algorithm>

namespace dem {

void Integrator::pull(const Particles& p) {
  motion_.resize(p.size());
  load_.resize(p.size());
  centre_.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    centre_[i] = Centre{p.x[i], p.y[i], p.z[i], p.radius[i]};
    motion_[i].setLinear(p.velocity(i));
    motion_[i].setAngular(p.angularVelocity(i));
    load_[i].setLinear({p.fx[i], p.fy[i], p.fz[i]});
    load_[i].setAngular({p.tx[i], p.ty[i], p.tz[i]});
  }
}

void Integrator::publish(Particles& p) const {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Lanes8 &m = motion_[i], &l = load_[i];
    p.x[i] = centre_[i].x; p.y[i] = centre_[i].y; p.z[i] = centre_[i].z;
    p.vx[i] = m.v[0]; p.vy[i] = m.v[1]; p.vz[i] = m.v[2];
    p.wx[i] = m.v[4]; p.wy[i] = m.v[5]; p.wz[i] = m.v[6];
    p.fx[i] = l.v[0]; p.fy[i] = l.v[1]; p.fz[i] = l.v[2];
    p.tx[i] = l.v[4]; p.ty[i] = l.v[5]; p.tz[i] = l.v[6];
  }
}

void Integrator::startList(const NeighbourList& list, const Particles& p, const std::vector<std::uint8_t>& active) {
  mobile_.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) mobile_[i] = active[i] && !p.fixed[i] ? 1.0 : 0.0;
  const std::size_t chunks = list.chunkCount();
  chunk_speed_sq_.assign(chunks, 0.0);
  chunk_lowest_.assign(chunks, 1e300);
  chunk_frame_.assign(chunks, Vec3{});
  chunk_frame_spread_.assign(chunks, 0.0);
  std::vector<std::uint8_t> on_fixed(chunks, 0);  // a chunk owning a pair with a fixed sphere
  for (std::size_t c = 0; c < chunks; ++c) {
    Vec3 sum{};
    double n = 0.0;
    for (std::size_t i = list.chunkBegin(c); i < list.chunkBegin(c + 1); ++i) {
      if (mobile_[i] != 0.0) chunk_lowest_[c] = std::min(chunk_lowest_[c], p.y[i]);
      sum += mobile_[i] * motion_[i].linear();
      n += mobile_[i];
      for (std::size_t k = list.begin(i); k < list.end(i); ++k) on_fixed[c] |= p.fixed[list.neighbours()[k]];
    }
    if (n > 0.0) chunk_frame_[c] = (1.0 / n) * sum;
  }
  // A pair owned by chunk c joins it to chunk c or c + 1 (NeighbourList), or to a fixed
  // sphere, at rest.
  frame_spread_ = 0.0;
  for (std::size_t c = 0; c < chunks; ++c) {
    double s = on_fixed[c] ? norm(chunk_frame_[c]) : 0.0;
    if (c + 1 < chunks) s = std::max(s, norm(chunk_frame_[c + 1] - chunk_frame_[c]));
    chunk_frame_spread_[c] = s;
    frame_spread_ = std::max(frame_spread_, s);
  }
}

VerletArrays Integrator::arrays(Particles& p) {
  return VerletArrays{centre_.data(), motion_.data(), load_.data(), p.inv_mass.data(), p.inv_inertia.data(),
                      mobile_.data()};
}

void Integrator::kickAndDrift(Particles& p, const NeighbourList& list, std::size_t c) {
  const DriftResult r =
      dem::kickAndDrift(arrays(p), constants_, 1, list.chunkBegin(c), list.chunkBegin(c + 1), chunk_frame_[c]);
  chunk_speed_sq_[c] = r.max_speed_sq;
  chunk_lowest_[c] = r.lowest_y;
}

void Integrator::finish(Particles& p, const NeighbourList& list, std::size_t c, bool drift_ahead) {
  const std::size_t b = list.chunkBegin(c), e = list.chunkBegin(c + 1);
  if (!drift_ahead) return halfKicks(arrays(p), constants_, b, e);
  const DriftResult r = dem::kickAndDrift(arrays(p), constants_, 2, b, e, chunk_frame_[c]);
  chunk_speed_sq_[c] = r.max_speed_sq;  // each chunk is finished once per pass
  chunk_lowest_[c] = r.lowest_y;
}

void Integrator::clearLoads(std::size_t b, std::size_t e) {
  std::fill(load_.begin() + static_cast<std::ptrdiff_t>(b), load_.begin() + static_cast<std::ptrdiff_t>(e), Lanes8{});
}

double Integrator::largestSpeedSq() const {
  double s = 0.0;
  for (const double c : chunk_speed_sq_) s = std::max(s, c);
  return s;
}

double Integrator::lowestCentre() const { return *std::min_element(chunk_lowest_.begin(), chunk_lowest_.end()); }

}  // namespace dem
