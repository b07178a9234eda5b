// Per-box coarse-graining moments, accumulated in one pass over the samples
// (doc/DESIGN.md Sec. 4; paper Sec. II, Eqs. for v, phi, u, sigma_c, sigma_s).
//
// For each Heaviside box b, summed over the particles j in the box and over the
// samples, with c_j the velocity, m_j the mass, V_j = (4/3) pi R_j^3 the volume
// and dr_j = r_j - r_b (minimum image):
//   N = sum 1, M = sum m, V = sum V_j,
//   sum c, sum m c, sum c(x)c, sum m c(x)c, sum dr, sum m dr,
//   sum dr(x)c, sum m dr(x)c, sum dr(x)dr, sum m dr(x)dr,
// and, over the contacts whose contact point r_c lies in the box,
//   sum f_ij (x) (r_i - r_j)   (the collisional stress times V_b)
// and their number. The fluctuation C = c - v - (grad v) dr and the streaming
// stress follow exactly from these after averaging (cg/fields.hpp), because C is
// linear in c and dr. Tensors are 3x3 row-major: slot + 3 i + j holds a_i b_j.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cg/box_grid.hpp"
#include "dem/contact_sample.hpp"

namespace cg {

// The moment slots of one box, in storage order. Each entry is the first slot of
// a scalar (1), vector (3) or tensor (9).
namespace moment {
constexpr std::size_t kCount = 0;                 // N
constexpr std::size_t kMass = 1;                  // sum m
constexpr std::size_t kVolume = 2;                // sum V_j
constexpr std::size_t kContacts = 3;              // number of contacts binned here
constexpr std::size_t kVelocity = 4;              // sum c_i
constexpr std::size_t kMassVelocity = 7;          // sum m c_i
constexpr std::size_t kVelocityVelocity = 10;     // sum c_i c_j
constexpr std::size_t kMassVelocityVelocity = 19; // sum m c_i c_j
constexpr std::size_t kOffset = 28;               // sum dr_i
constexpr std::size_t kMassOffset = 31;           // sum m dr_i
constexpr std::size_t kOffsetVelocity = 34;       // sum dr_i c_j
constexpr std::size_t kMassOffsetVelocity = 43;   // sum m dr_i c_j
constexpr std::size_t kOffsetOffset = 52;         // sum dr_i dr_j
constexpr std::size_t kMassOffsetOffset = 61;     // sum m dr_i dr_j
constexpr std::size_t kForceBranch = 70;          // sum f_i (r_i - r_j)_j over contacts
constexpr std::size_t kPerBox = 79;               // K, the number of slots per box
}  // namespace moment

// Names of the K slots in storage order ("count", "c_x", "dr_c_xy", ...), for the
// "cg_moment_names" file attribute.
std::vector<std::string> momentNames();

class MomentAccumulator {
 public:
  explicit MomentAccumulator(const BoxGrid& grid);

  // One sample's particles (arrays of length n), or those with include[j] != 0 (the
  // engine's arrays can be passed as they are). Particles outside a bounded axis
  // (e.g. below the bin's outlet) fall in no box and are skipped. On the tiled path
  // the OpenMP threads share the sweep by runs of whole boxes, taken row by row in
  // height (the engine's chunks are layers: each thread reads mostly its own).
  void addParticles(std::size_t n, const double* x, const double* y, const double* z,
                    const double* vx, const double* vy, const double* vz,
                    const double* radius, const double* mass, const std::uint8_t* include = nullptr);
  // One sample's contacts, each binned by its contact point r_c; a sample's
  // contacts may come in several calls.
  void addContacts(const dem::ContactList& contacts) { addContacts(contacts.data(), contacts.size()); }
  void addContacts(const dem::ContactSample* contacts, std::size_t count);
  // The contacts of the lists in order, as if added list by list; on the tiled path
  // with more than one OpenMP thread, each thread adds those that fall in its own rows
  // of boxes (the same sums bit for bit). The lists are meant to be the engine's
  // chunks (Simulation::contactsByChunk): layers in height.
  void addContactLists(const std::vector<dem::ContactList>& lists);
  // Closes the sample: the fields divide by the number of samples.
  void endSample() { ++samples_; }

  // Adds another accumulator's sums (same grid shape): pooling two batches.
  void merge(const MomentAccumulator& other);

  const BoxGrid& grid() const { return grid_; }
  // [n_z, n_y, n_x, K], row-major.
  const std::vector<double>& sums() const {
    foldContacts();
    return sums_;
  }
  std::size_t samples() const { return samples_; }
  // Sets the sums and sample count from a checkpoint (same grid shape; throws otherwise).
  void restore(std::vector<double> sums, std::size_t samples);

 private:
  // The one place each adds its terms, compiled once (noinline): the compiler's
  // choice of fused multiply-adds then cannot differ between the serial and the
  // parallel callers, and the sums are the same bit for bit on any thread count.
  [[gnu::noinline]] void addParticle(double* box, const double dr[3], const double c[3], double m, double volume);
  [[gnu::noinline]] void addContact(std::size_t box, const dem::ContactSample& contact);
  // Copies the contact sums into their slots of sums_.
  void foldContacts() const;
  static std::size_t contactSlot(std::size_t k);
  // Sets the contact sums from their slots of sums_ (after a restore or a merge).
  void splitContacts();
  BoxGrid grid_;
  // The particles' slots of each box; its contact slots are written from
  // contact_sums_ when sums() is asked for.
  mutable std::vector<double> sums_;
  mutable bool contacts_folded_ = true;
  // The contact slots of each box, apart: [box][count, f_branch (9)], 80 bytes a box
  // instead of three of the box's ten cache lines. The contacts come in the order of
  // their owners, near in space, so adding each where it falls runs through a
  // compact array a few rows at a time (no sort by box).
  static constexpr std::size_t kContactSlots = 10;
  std::vector<double> contact_sums_;
  std::size_t samples_ = 0;
  bool tiled_;                    // every axis has h == w: one box per point
  // Reused per-axis membership lists of the general (h != w) path.
  std::vector<AxisHit> hits_x_, hits_y_, hits_z_;
  // The tiled path's items of one call in box order (boxOrder): each item's box (or
  // kNoBox), its place in the sweep's order of boxes (y slowest, then z, then x), and
  // its offset; the items' order; the count per box.
  static constexpr std::size_t kNoBox = static_cast<std::size_t>(-1);
  // Below this many particles or contacts a call runs on one thread.
  static constexpr std::size_t kParallelItems = 2048;
  // addContactLists': each contact's box, the contacts per row of boxes found by each
  // thread, and the rows each thread adds
  std::vector<std::vector<std::size_t>> contact_box_;
  std::vector<std::size_t> row_count_, row_split_;
  std::vector<std::size_t> item_box_, item_key_, item_order_, box_start_;
  std::vector<double> item_offset_;
  template <class Point>
  void boxOrder(std::size_t n, Point point, const std::uint8_t* include);
  // The tiled path's one box of a point (and its axis hits), or kNoBox.
  std::size_t tiledBox(double x, double y, double z, AxisHit& hx, AxisHit& hy, AxisHit& hz) const;
  // The general path: every box containing the point, with its offset.
  template <class Visit>
  void forEachBox(double x, double y, double z, Visit visit);
};

}  // namespace cg
