#include "cg/moments.hpp"

#include <omp.h>

#include <array>
#include <cmath>
#include <stdexcept>

namespace cg {

namespace {

constexpr double kPi = 3.14159265358979323846;
// How many points ahead the sweeps prefetch their box's lines: the boxes come in
// memory order but with gaps, which the hardware prefetcher does not follow.
constexpr std::size_t kAhead = 8;
const char* const kAxis[3] = {"x", "y", "z"};

// Prefetches, for writing, the lines of a box's slots [first, end).
void prefetchSlots(const double* box, std::size_t first, std::size_t end) {
  for (std::size_t b = first; b < end; b += 8) __builtin_prefetch(box + b, 1, 3);
  __builtin_prefetch(box + end - 1, 1, 3);
}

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
      contact_sums_(grid.boxCount() * kContactSlots, 0.0),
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

std::size_t MomentAccumulator::tiledBox(double x, double y, double z, AxisHit& hx, AxisHit& hy, AxisHit& hz) const {
  return grid_.tiledHit(0, x, hx) && grid_.tiledHit(1, y, hy) && grid_.tiledHit(2, z, hz)
             ? grid_.index(hx.box, hy.box, hz.box)
             : kNoBox;
}

template <class Visit>
void MomentAccumulator::forEachBox(double x, double y, double z, Visit visit) {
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

// The box of each of n points (point(j): the j-th as x, y, z; only those with
// include[j] != 0 when include is given) and a stable counting sort of the points by
// box: item_order_ lists the points box by box, each box's in their given order.
// Adding them in that order gives every box the same sums, bit for bit, as adding
// them as they come, but the sweep runs through the 7 MB of sums a row of boxes at a
// time instead of jumping a box's ten cache lines at a time: that was most of a
// sample's cost. The boxes go y slowest, then z, then x: a row in height is a few
// stretches of memory (one per z), and a run of rows is a layer of the engine's
// chunks, which the thread that sweeps it has in its cache.
template <class Point>
void MomentAccumulator::boxOrder(std::size_t n, Point point, const std::uint8_t* include) {
  item_box_.resize(n);
  item_key_.resize(n);
  item_offset_.resize(3 * n);
  box_start_.assign(grid_.boxCount() + 1, 0);
  const std::size_t nx = grid_.x().count, nz = grid_.z().count;
#pragma omp parallel for schedule(static) if (n >= kParallelItems)
  for (std::size_t j = 0; j < n; ++j) {
    AxisHit hx, hy, hz;
    if (include && !include[j]) {
      item_box_[j] = kNoBox;
      continue;
    }
    const std::array<double, 3> r = point(j);
    item_box_[j] = tiledBox(r[0], r[1], r[2], hx, hy, hz);
    if (item_box_[j] == kNoBox) continue;
    item_key_[j] = (hy.box * nz + hz.box) * nx + hx.box;
    item_offset_[3 * j] = hx.offset; item_offset_[3 * j + 1] = hy.offset; item_offset_[3 * j + 2] = hz.offset;
  }
  for (std::size_t j = 0; j < n; ++j)
    if (item_box_[j] != kNoBox) ++box_start_[item_key_[j] + 1];
  for (std::size_t b = 0; b < grid_.boxCount(); ++b) box_start_[b + 1] += box_start_[b];
  item_order_.resize(box_start_.back());
  for (std::size_t j = 0; j < n; ++j)
    if (item_box_[j] != kNoBox) item_order_[box_start_[item_key_[j]]++] = j;
}

void MomentAccumulator::addParticles(std::size_t n, const double* x, const double* y,
                                     const double* z, const double* vx, const double* vy,
                                     const double* vz, const double* radius, const double* mass,
                                     const std::uint8_t* include) {
  if (tiled_) {
    boxOrder(n, [&](std::size_t j) { return std::array<double, 3>{x[j], y[j], z[j]}; }, include);
    // Each thread sweeps a run of whole boxes: every box's sum runs over its
    // particles in their given order, whatever the thread count.
    const std::size_t items = item_order_.size();
    auto boxBoundary = [&](std::size_t k) {
      while (k > 0 && k < items && item_box_[item_order_[k]] == item_box_[item_order_[k - 1]]) ++k;
      return k;
    };
#pragma omp parallel if (items >= kParallelItems)
    {
      const std::size_t t = static_cast<std::size_t>(omp_get_thread_num()),
                        nt = static_cast<std::size_t>(omp_get_num_threads());
      const std::size_t k1 = boxBoundary(items * (t + 1) / nt);
      for (std::size_t k = boxBoundary(items * t / nt); k < k1; ++k) {
        const std::size_t j = item_order_[k];
        if (k + kAhead < k1)  // the particle moments lie in the slots before f_branch
          prefetchSlots(&sums_[item_box_[item_order_[k + kAhead]] * moment::kPerBox], 0, moment::kForceBranch);
        const double c[3] = {vx[j], vy[j], vz[j]};
        const double volume = (4.0 / 3.0) * kPi * radius[j] * radius[j] * radius[j];
        addParticle(&sums_[item_box_[j] * moment::kPerBox], &item_offset_[3 * j], c, mass[j], volume);
      }
    }
    return;
  }
  // the general path (h != w, tests and offline use): serial
  for (std::size_t j = 0; j < n; ++j) {
    if (include && !include[j]) continue;
    const double c[3] = {vx[j], vy[j], vz[j]};
    const double volume = (4.0 / 3.0) * kPi * radius[j] * radius[j] * radius[j];
    forEachBox(x[j], y[j], z[j], [&](std::size_t box, const double dr[3]) {
      addParticle(&sums_[box * moment::kPerBox], dr, c, mass[j], volume);
    });
  }
}

void MomentAccumulator::addContact(std::size_t box, const dem::ContactSample& contact) {
  const double f[3] = {contact.force_on_i.x, contact.force_on_i.y, contact.force_on_i.z};
  const double branch[3] = {contact.branch.x, contact.branch.y, contact.branch.z};
  double* slot = &contact_sums_[box * kContactSlots];
  slot[0] += 1.0;
  addOuter(slot + 1, f, branch, 1.0);
}

void MomentAccumulator::addContacts(const dem::ContactSample* contacts, std::size_t count) {
  contacts_folded_ = false;
  if (tiled_) {
    for (std::size_t k = 0; k < count; ++k) {
      AxisHit hx, hy, hz;
      const dem::Vec3& r = contacts[k].point;
      if (const std::size_t box = tiledBox(r.x, r.y, r.z, hx, hy, hz); box != kNoBox) addContact(box, contacts[k]);
    }
    return;
  }
  for (std::size_t k = 0; k < count; ++k)
    forEachBox(contacts[k].point.x, contacts[k].point.y, contacts[k].point.z,
               [&](std::size_t box, const double*) { addContact(box, contacts[k]); });
}

void MomentAccumulator::addContactLists(const std::vector<dem::ContactList>& lists) {
  std::size_t total = 0;
  for (const dem::ContactList& list : lists) total += list.size();
  const int nt = omp_get_max_threads();
  if (!tiled_ || total < kParallelItems || nt == 1) {
    for (const dem::ContactList& list : lists) addContacts(list);
    return;
  }
  contacts_folded_ = false;
  const std::size_t nx = grid_.x().count, ny = grid_.y().count;
  contact_box_.resize(lists.size());
  row_count_.assign(static_cast<std::size_t>(nt) * (ny + 1), 0);
  row_split_.assign(nt + 1, ny);
#pragma omp parallel num_threads(nt)
  {
    const std::size_t t = static_cast<std::size_t>(omp_get_thread_num()),
                      here = static_cast<std::size_t>(omp_get_num_threads());
    // the boxes of the lists in about this thread's share, in order (those the engine
    // made on this thread, when its share was even), and a count per row of boxes
    std::size_t* rows = &row_count_[t * (ny + 1)];
    for (std::size_t l = lists.size() * t / here; l < lists.size() * (t + 1) / here; ++l) {
      const dem::ContactList& list = lists[l];
      std::vector<std::size_t>& box = contact_box_[l];
      box.resize(list.size());
      for (std::size_t k = 0; k < list.size(); ++k) {
        AxisHit hx, hy, hz;
        const dem::Vec3& r = list[k].point;
        box[k] = tiledBox(r.x, r.y, r.z, hx, hy, hz);
        ++rows[box[k] != kNoBox ? hy.box : ny];
      }
    }
#pragma omp barrier
#pragma omp single
    {
      // rows of boxes shared out in order by their contacts: thread u adds the
      // contacts of rows [row_split_[u], row_split_[u + 1]), which lie mostly in its
      // own lists (the engine's chunks are layers in height)
      std::size_t in_boxes = 0;
      for (std::size_t u = 0; u < here; ++u)
        for (std::size_t r = 0; r < ny; ++r) in_boxes += row_count_[u * (ny + 1) + r];
      std::size_t seen = 0, u = 1;
      row_split_[0] = 0;
      for (std::size_t r = 0; r < ny && u < here; ++r) {
        for (std::size_t v = 0; v < here; ++v) seen += row_count_[v * (ny + 1) + r];
        while (u < here && seen >= in_boxes * u / here) row_split_[u++] = r + 1;
      }
      for (; u <= here; ++u) row_split_[u] = ny;
    }  // its barrier: the splits known
    const std::size_t lo = row_split_[t], hi = row_split_[t + 1];
    for (std::size_t l = 0; l < lists.size(); ++l)
      for (std::size_t k = 0; k < lists[l].size(); ++k) {
        const std::size_t b = contact_box_[l][k];
        if (b == kNoBox) continue;
        if (const std::size_t row = (b / nx) % ny; row >= lo && row < hi) addContact(b, lists[l][k]);
      }
  }
}

// Slot k of a box's record in contact_sums_ is this slot of its record in sums_.
std::size_t MomentAccumulator::contactSlot(std::size_t k) {
  return k == 0 ? moment::kContacts : moment::kForceBranch + (k - 1);
}

void MomentAccumulator::foldContacts() const {
  if (contacts_folded_) return;
  for (std::size_t b = 0; b < grid_.boxCount(); ++b)
    for (std::size_t k = 0; k < kContactSlots; ++k)
      sums_[b * moment::kPerBox + contactSlot(k)] = contact_sums_[b * kContactSlots + k];
  contacts_folded_ = true;
}

// The contact slots of sums_ (all of which it holds) into contact_sums_.
void MomentAccumulator::splitContacts() {
  for (std::size_t b = 0; b < grid_.boxCount(); ++b)
    for (std::size_t k = 0; k < kContactSlots; ++k)
      contact_sums_[b * kContactSlots + k] = sums_[b * moment::kPerBox + contactSlot(k)];
  contacts_folded_ = true;
}

void MomentAccumulator::merge(const MomentAccumulator& other) {
  if (other.sums_.size() != sums_.size())
    throw std::invalid_argument("MomentAccumulator::merge: other has " +
                                std::to_string(other.sums_.size()) + " moment slots, this has " +
                                std::to_string(sums_.size()));
  foldContacts();
  const std::vector<double>& theirs = other.sums();
  for (std::size_t k = 0; k < sums_.size(); ++k) sums_[k] += theirs[k];
  splitContacts();
  samples_ += other.samples_;
}

void MomentAccumulator::restore(std::vector<double> sums, std::size_t samples) {
  if (sums.size() != sums_.size())
    throw std::invalid_argument("coarse-graining restore: " + std::to_string(sums.size()) + " sums for a grid of " +
                                std::to_string(sums_.size()));
  sums_ = std::move(sums);
  splitContacts();
  samples_ = samples;
}

}  // namespace cg
