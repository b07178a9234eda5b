#include "cg/moments.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace cg {

namespace {

constexpr double kPi = 3.14159265358979323846;
const char* const kAxis[3] = {"x", "y", "z"};

void addVector(double* slot, const double a[3], double scale) {
  for (int i = 0; i < 3; ++i) slot[i] += scale * a[i];
}

void addOuter(double* slot, const double a[3], const double b[3], double scale) {
  for (int i = 0; i < 3; ++i) {
    const double sa = scale * a[i];
    for (int j = 0; j < 3; ++j) slot[3 * i + j] += sa * b[j];
  }
}

}  // namespace

std::vector<std::string> momentNames() {
  struct Block {
    std::size_t first;
    const char* name;
    int rank;
  };
  const Block blocks[] = {
      {moment::kCount, "count", 0},
      {moment::kMass, "mass", 0},
      {moment::kVolume, "volume", 0},
      {moment::kContacts, "contacts", 0},
      {moment::kVelocity, "c", 1},
      {moment::kMassVelocity, "m_c", 1},
      {moment::kVelocityVelocity, "c_c", 2},
      {moment::kMassVelocityVelocity, "m_c_c", 2},
      {moment::kOffset, "dr", 1},
      {moment::kMassOffset, "m_dr", 1},
      {moment::kOffsetVelocity, "dr_c", 2},
      {moment::kMassOffsetVelocity, "m_dr_c", 2},
      {moment::kOffsetOffset, "dr_dr", 2},
      {moment::kMassOffsetOffset, "m_dr_dr", 2},
      {moment::kForceBranch, "f_branch", 2},
  };
  std::vector<std::string> names;
  for (const Block& b : blocks) {
    if (names.size() != b.first) throw std::logic_error("moment slot table out of order");
    const std::string base = b.name;
    if (b.rank == 0) names.push_back(base);
    if (b.rank == 1)
      for (int i = 0; i < 3; ++i) names.push_back(base + "_" + kAxis[i]);
    if (b.rank == 2)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) names.push_back(base + "_" + kAxis[i] + kAxis[j]);
  }
  if (names.size() != moment::kPerBox) throw std::logic_error("moment slot table incomplete");
  return names;
}

MomentAccumulator::MomentAccumulator(const BoxGrid& grid)
    : grid_(grid),
      sums_(grid.boxCount() * moment::kPerBox, 0.0),
      tiled_(grid.x().exactTiling() && grid.y().exactTiling() && grid.z().exactTiling()) {}

void MomentAccumulator::addParticle(double* box, const double dr[3], const double c[3], double m,
                                    double volume) {
  box[moment::kCount] += 1.0;
  box[moment::kMass] += m;
  box[moment::kVolume] += volume;
  addVector(box + moment::kVelocity, c, 1.0);
  addVector(box + moment::kMassVelocity, c, m);
  addOuter(box + moment::kVelocityVelocity, c, c, 1.0);
  addOuter(box + moment::kMassVelocityVelocity, c, c, m);
  addVector(box + moment::kOffset, dr, 1.0);
  addVector(box + moment::kMassOffset, dr, m);
  addOuter(box + moment::kOffsetVelocity, dr, c, 1.0);
  addOuter(box + moment::kMassOffsetVelocity, dr, c, m);
  addOuter(box + moment::kOffsetOffset, dr, dr, 1.0);
  addOuter(box + moment::kMassOffsetOffset, dr, dr, m);
}

template <class Visit>
void MomentAccumulator::forEachBox(double x, double y, double z, Visit visit) {
  if (tiled_) {
    AxisHit hx, hy, hz;
    if (grid_.tiledHit(0, x, hx) && grid_.tiledHit(1, y, hy) && grid_.tiledHit(2, z, hz)) {
      const double dr[3] = {hx.offset, hy.offset, hz.offset};
      visit(grid_.index(hx.box, hy.box, hz.box), dr);
    }
    return;
  }
  grid_.axisHits(0, x, hits_x_);
  grid_.axisHits(1, y, hits_y_);
  grid_.axisHits(2, z, hits_z_);
  for (const AxisHit& hz : hits_z_)
    for (const AxisHit& hy : hits_y_)
      for (const AxisHit& hx : hits_x_) {
        const double dr[3] = {hx.offset, hy.offset, hz.offset};
        visit(grid_.index(hx.box, hy.box, hz.box), dr);
      }
}

void MomentAccumulator::addParticles(std::size_t n, const double* x, const double* y,
                                     const double* z, const double* vx, const double* vy,
                                     const double* vz, const double* radius, const double* mass) {
  // Serial on purpose: the sums then do not depend on the thread count, and
  // one sample of 10^4 particles and 3 x 10^4 contacts costs about 2 ms.
  for (std::size_t j = 0; j < n; ++j) {
    const double c[3] = {vx[j], vy[j], vz[j]};
    const double volume = (4.0 / 3.0) * kPi * radius[j] * radius[j] * radius[j];
    forEachBox(x[j], y[j], z[j], [&](std::size_t box, const double dr[3]) {
      addParticle(&sums_[box * moment::kPerBox], dr, c, mass[j], volume);
    });
  }
}

void MomentAccumulator::addContacts(const dem::ContactList& contacts) {
  for (const dem::ContactSample& contact : contacts) {
    const double f[3] = {contact.force_on_i.x, contact.force_on_i.y, contact.force_on_i.z};
    const double branch[3] = {contact.branch.x, contact.branch.y, contact.branch.z};
    forEachBox(contact.point.x, contact.point.y, contact.point.z,
               [&](std::size_t box, const double*) {
                 double* slot = &sums_[box * moment::kPerBox];
                 slot[moment::kContacts] += 1.0;
                 addOuter(slot + moment::kForceBranch, f, branch, 1.0);
               });
  }
}

void MomentAccumulator::merge(const MomentAccumulator& other) {
  if (other.sums_.size() != sums_.size())
    throw std::invalid_argument("MomentAccumulator::merge: other has " +
                                std::to_string(other.sums_.size()) + " moment slots, this has " +
                                std::to_string(sums_.size()));
  for (std::size_t k = 0; k < sums_.size(); ++k) sums_[k] += other.sums_[k];
  samples_ += other.samples_;
}

void MomentAccumulator::restore(std::vector<double> sums, std::size_t samples) {
  if (sums.size() != sums_.size())
    throw std::invalid_argument("coarse-graining restore: " + std::to_string(sums.size()) + " sums for a grid of " +
                                std::to_string(sums_.size()));
  sums_ = std::move(sums);
  samples_ = samples;
}

}  // namespace cg
