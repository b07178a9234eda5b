// The force pass: the contact law over the neighbour list's pairs and the base, chunk by
// chunk, each pair once and added to both spheres (src/dem/README.md). Within a chunk,
// blocks of owners go through a branch-free distance test that compacts the touching
// pairs, then the law on those (dem/contact_block.hpp); between refreshes only the near
// pairs (dem/near_pairs.hpp) are tested. The same unit lists the contacts for the
// coarse-graining and the diagnostics.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "dem/chunk_schedule.hpp"
#include "dem/contact_block.hpp"
#include "dem/contact_law.hpp"
#include "dem/contact_sample.hpp"
#include "dem/domain.hpp"
#include "dem/flat_base.hpp"
#include "dem/lanes8.hpp"
#include "dem/near_pairs.hpp"
#include "dem/neighbour_list.hpp"
#include "dem/particles.hpp"
#include "dem/touching_pairs.hpp"

namespace dem {

// The spheres a pass reads (positions, radii, masks, motion, the centres' lines) and
// the loads it adds to (null for the contacts' listing and count, which add nothing).
struct PassSpheres {
  const Particles& p;
  const std::uint8_t* active;
  const Lanes8* motion;
  const Centre* centre;
  Lanes8* load;
};

class ForcePass {
 public:
  ForcePass(const ContactParameters& contact, const Domain& domain, std::optional<FlatBase> base, double near_skin);

  // After a list build: gamma_n per listed pair, the largest mobile radius, and every
  // chunk's near pairs to refresh.
  void startList(const NeighbourList& list, const Particles& p, const std::vector<std::uint8_t>& active);

  // Before passes on `threads` threads, outside their parallel region; after them, the
  // refreshes counted, less those of `thrown_away` chunks' passes that were undone.
  void startPasses(int threads);
  void endPasses(long thrown_away);

  // Chunk c's pairs, and its spheres' base contacts where one may reach the base
  // (lowest: the chunk's lowest mobile centre), on thread t: race-free with the other
  // chunks of its parity. travel: as NearPairs::beginPass.
  void chunk(std::size_t c, const NeighbourList& list, const PassSpheres& s, std::optional<double> travel,
             double lowest, int t);

  // Every contact, each pair once and the base contacts, those of chunk c's owners in
  // lists[c] (resized to the chunks, capacities kept), made in parallel over the chunks:
  // each thread the chunks of its home run in the schedule's passes, whose particles
  // are in its cache. In chunk order the same list for any thread count. Between passes.
  void contactsByChunk(const NeighbourList& list, const PassSpheres& s, const ChunkSchedule& schedule,
                       std::vector<ContactList>& lists) const;
  // Touching pairs and base contacts.
  std::size_t contactCount(const NeighbourList& list, const PassSpheres& s) const;

  NearPairs& nearPairs() { return near_; }
  const NearPairs& nearPairs() const { return near_; }
  std::size_t nearPairCount(const NeighbourList& list) const;  // at the last refresh

 private:
  // Each thread's scratch, kept from pass to pass: the touching pairs of the current
  // block of owners (their place among the near pairs), their geometry, kinematics and
  // forces. A cache line of its own per thread: no false sharing.
  struct alignas(64) Scratch {
    std::vector<std::uint32_t> slot;
    ContactBlock block;
    long refreshes = 0;  // chunks whose near pairs it refreshed, these passes
  };
  // A touching pair owned by i (slot k, neighbour j) or the base (slot = j = -1).
  struct Touch {
    long slot, j;
    Vec3 n_ij;
    double overlap;
    Vec3 point_on_j;  // r_j in i's periodic frame, or the base point
    double R_j;       // 0 for the base
    double gamma_n;
  };
  // visit(Touch) for each pair owned by i that touches, then the base: the
  // diagnostics' view, one pair at a time; the pass has its own branch-free loop.
  // Chunk c's contacts into out (cleared first): its owners' in order, each owner's pairs
  // then its base contact.
  void contacts(std::size_t c, const NeighbourList& list, const PassSpheres& s, Scratch& scratch,
                ContactList& out) const;
  template <typename Visit>
  void forEachContactOf(std::size_t i, const NeighbourList& list, const Particles& p, Visit&& visit) const;
  [[gnu::always_inline]] inline PairForce forceOn(std::size_t i, const Touch& contact, const PassSpheres& s) const;
  // sphere i, at ri, against the base
  [[gnu::always_inline]] inline std::optional<Touch> baseTouch(std::size_t i, const Particles& p, Vec3 ri) const;

  ContactCoefficients coefficients_;
  Domain domain_;
  std::optional<FlatBase> base_;
  double near_skin_;
  NearPairs near_;
  std::vector<double> pair_damping_;     // gamma_n per list slot
  double largest_mobile_radius_ = 0.0;  // a chunk whose lowest centre is this far above the base misses it
  std::vector<Scratch> scratch_;
  mutable std::vector<Scratch> contact_scratch_;  // contactsByChunk()'s, one per thread
};

}  // namespace dem
