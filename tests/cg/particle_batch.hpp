// Test helper: one sample's particles as the plain arrays the accumulator takes.
#pragma once
#include <cstddef>
#include <vector>

#include "cg/moments.hpp"

namespace cg_test {

struct ParticleBatch {
  std::vector<double> x, y, z, vx, vy, vz, radius, mass;

  void add(double px, double py, double pz, double cx, double cy, double cz, double r = 0.5,
           double m = 1.0) {
    x.push_back(px); y.push_back(py); z.push_back(pz);
    vx.push_back(cx); vy.push_back(cy); vz.push_back(cz);
    radius.push_back(r); mass.push_back(m);
  }
  std::size_t size() const { return x.size(); }
  void addTo(cg::MomentAccumulator& acc) const {
    acc.addParticles(size(), x.data(), y.data(), z.data(), vx.data(), vy.data(), vz.data(),
                     radius.data(), mass.data());
  }
};

}  // namespace cg_test
