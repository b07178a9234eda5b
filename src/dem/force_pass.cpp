#include "dem/force_pass.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace dem {

ForcePass::ForcePass(const ContactParameters& contact, const Domain& domain, std::optional<FlatBase> base,
                     double near_skin)
    : coefficients_(makeCoefficients(contact)),
      domain_(domain),
      base_(std::move(base)),
      near_skin_(near_skin),
      near_(near_skin) {}

void ForcePass::startList(const NeighbourList& list, const Particles& p, const std::vector<std::uint8_t>& active) {
  near_.reset(list.pairCount(), p.size(), list.chunkCount());
  largest_mobile_radius_ = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (active[i] && !p.fixed[i]) largest_mobile_radius_ = std::max(largest_mobile_radius_, p.radius[i]);
  // gamma_n depends on the pair only: once per build, not once per step; one flat
  // (vector) loop over the slots, not an inner loop of four or five per owner
  const std::int32_t* nb = list.neighbours().data();
  const std::int32_t* own = list.owners().data();
  const double* inv_mass = p.inv_mass.data();
  const std::size_t pairs = list.pairCount();
  pair_damping_.resize(pairs);
  double* gamma = pair_damping_.data();
  const ContactCoefficients kc = coefficients_;
#pragma omp parallel for schedule(static) firstprivate(nb, own, inv_mass, gamma, kc)  // private: no reload per slot
  for (std::size_t k = 0; k < pairs; ++k) gamma[k] = normalDamping(kc, inv_mass[own[k]] + inv_mass[nb[k]]);
}

void ForcePass::startPasses(int threads) {
  if (scratch_.size() < static_cast<std::size_t>(threads)) scratch_.resize(threads);
  for (Scratch& f : scratch_) f.refreshes = 0;
}

void ForcePass::endPasses(long thrown_away) {
  long refreshed = -thrown_away;
  for (const Scratch& f : scratch_) refreshed += f.refreshes;
  near_.countRefreshes(refreshed);
}

// Calls visit(Touch) for each pair owned by i that touches, then for the base.
template <typename Visit>
void ForcePass::forEachContactOf(std::size_t i, const NeighbourList& list, const Particles& p, Visit&& visit) const {
  const Domain& d = domain_;
  const double xi = p.x[i], yi = p.y[i], zi = p.z[i];
  const double Ri = p.radius[i];
  const auto& nb = list.neighbours();
  for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
    const std::size_t j = static_cast<std::size_t>(nb[k]);
    const double dx = Domain::nearImage(p.x[j] - xi, d.x_length);
    const double dy = p.y[j] - yi;
    const double dz = Domain::nearImage(p.z[j] - zi, d.z_length);
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double rc = Ri + p.radius[j];
    if (r2 >= rc * rc) continue;
    const double inv_r = 1.0 / std::sqrt(r2);
    visit(Touch{static_cast<long>(k), static_cast<long>(j), Vec3{dx * inv_r, dy * inv_r, dz * inv_r},
                rc - r2 * inv_r, Vec3{xi + dx, yi + dy, zi + dz}, p.radius[j], pair_damping_[k]});
  }
  if (const std::optional<Touch> c = baseTouch(i, p, p.position(i))) visit(*c);
}

inline std::optional<ForcePass::Touch> ForcePass::baseTouch(std::size_t i, const Particles& p, Vec3 ri) const {
  const double Ri = p.radius[i];
  if (!base_ || ri.y - base_->height >= Ri) return std::nullopt;
  const Vec3 q = base_->nearestSolidPoint(ri);
  const Vec3 dq = q - ri;
  const double r2 = dot(dq, dq);
  if (r2 >= Ri * Ri || r2 <= 0.0) return std::nullopt;
  const double r = std::sqrt(r2);
  return Touch{-1L, -1L, (1.0 / r) * dq, Ri - r, q, 0.0, normalDamping(coefficients_, p.inv_mass[i])};
}

inline PairForce ForcePass::forceOn(std::size_t i, const Touch& c, const PassSpheres& s) const {
  const std::size_t j = static_cast<std::size_t>(c.j);
  const Lanes8& mi = s.motion[i];
  const double Ri = s.p.radius[i];
  const Vec3 rel = c.j >= 0 ? contactVelocity(mi.linear(), s.motion[j].linear(), mi.angular(),
                                              s.motion[j].angular(), Ri, c.R_j, c.n_ij)
                            : contactVelocity(mi.linear(), {}, mi.angular(), {}, Ri, 0.0, c.n_ij);
  return contactForce(coefficients_, c.n_ij, c.overlap, rel, Ri, c.R_j, c.gamma_n);
}

// Chunk c's pairs, each once and added to both spheres (race-free by the chunks' order):
// a branch-free distance test, then the law on the touching pairs (src/dem/README.md).
void ForcePass::chunk(std::size_t c, const NeighbourList& list, const PassSpheres& s, std::optional<double> travel,
                      double lowest, int t) {
  const double Lx = domain_.x_length, Lz = domain_.z_length;
  const std::int32_t* nb = list.neighbours().data();
  const std::int32_t* own = list.owners().data();
  const Particles& p = s.p;
  const double* R = p.radius.data();
  const Lanes8* motion = s.motion;
  Lanes8* load = s.load;
  const std::uint8_t* fixed = p.fixed.data();
  const std::uint8_t* active = s.active;
  const double* gamma = pair_damping_.data();
  const ContactCoefficients kc = coefficients_;
  const double near_gap = near_skin_;
  std::int32_t *near_i = near_.first(), *near_j = near_.second();
  double* near_gamma = near_.gamma();
  std::uint32_t* near_end = near_.blockEnds();
  Scratch& scratch = scratch_[t];
  std::vector<std::uint32_t>& slot = scratch.slot;
  ContactBlock& q = scratch.block;

  const bool refresh = near_.beginPass(c, travel);
  // The base's test per sphere only where a sphere of the chunk may reach it (in the
  // bin, the lowest few chunks): a sphere whose centre is R_max above it misses it.
  const bool base_in_reach = base_ && lowest - base_->height < largest_mobile_radius_;
  for (std::size_t i0 = list.chunkBegin(c); i0 < list.chunkBegin(c + 1); i0 += kOwnerBlock) {
    const std::size_t i1 = std::min(i0 + kOwnerBlock, list.chunkBegin(c + 1));
    // Branch-free distance test over the block's pairs, compacting the touching ones
    // (slot: their place among the near pairs). Fixed owners own no pair; an owner
    // that has left (parked far below) touches nothing.
    const std::size_t b = list.begin(i0), e = list.begin(i1);
    q.reserve(e - b);  // room for every pair: the compaction writes before it knows
    if (slot.size() < e - b) slot.resize(e - b);
    const PairPositions at{s.centre, Lx, Lz};
    std::size_t nh = 0;
    if (refresh) {
      const RefreshedPairs r =
          refreshNearPairs(at, own, nb, gamma, near_gap, b, e, near_i, near_j, near_gamma, q, slot.data());
      near_end[i0] = static_cast<std::uint32_t>(r.near_end);
      nh = r.touching;
    } else {
      nh = touchingNearPairs(at, near_i, near_j, b, near_end[i0], q, slot.data());
    }
    q.size = nh;
    // The contact law on each touching pair, added to both spheres, in three flat
    // passes: gather each pair's kinematics, the law itself as one vector loop over
    // the block's contacts, then add the results to both spheres.
    // Each sphere's (v, w) and (f, T) is one line (dem/lanes8.hpp): a pair reads
    // two lines in the gather and updates two in the scatter.
    const BlockPairs pairs{slot.data(), near_i, near_j, near_gamma};
    gatherKinematics(pairs, R, motion, q);
    applyContactLaw(kc, q);
    scatterResults(pairs, fixed, q, load);
    if (!base_in_reach) continue;
    for (std::size_t i = i0; i < i1; ++i) {
      if (!active[i] || fixed[i]) continue;
      const Centre& at = s.centre[i];  // the particles' arrays hold the positions of the last publish
      if (const std::optional<Touch> th = baseTouch(i, p, Vec3{at.x, at.y, at.z})) {
        const PairForce pf = forceOn(i, *th, s);
        load[i].setLinear(load[i].linear() + pf.force_on_i);
        load[i].setAngular(load[i].angular() + pf.torque_on_i);
      }
    }
  }
  if (refresh) {
    near_.refreshed(c);
    ++scratch.refreshes;
  }
}

std::size_t ForcePass::nearPairCount(const NeighbourList& list) const {
  std::size_t n = 0;
  for (std::size_t c = 0; c < list.chunkCount(); ++c)
    for (std::size_t i0 = list.chunkBegin(c); i0 < list.chunkBegin(c + 1); i0 += kOwnerBlock)
      n += near_.blockEnd(i0) - list.begin(i0);
  return n;
}

std::size_t ForcePass::contactCount(const NeighbourList& list, const PassSpheres& s) const {
  std::size_t count = 0;
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    if (!s.active[i] || s.p.fixed[i]) continue;
    forEachContactOf(i, list, s.p, [&](const Touch&) { ++count; });
  }
  return count;
}

void ForcePass::contactsByChunk(const NeighbourList& list, const PassSpheres& s, const ChunkSchedule& schedule,
                                std::vector<ContactList>& lists) const {
  const std::size_t chunks = list.chunkCount();
  lists.resize(chunks);
  const int nt = omp_get_max_threads();
  if (contact_scratch_.size() < static_cast<std::size_t>(nt)) contact_scratch_.resize(nt);
  const bool homes = schedule.threads() == nt && schedule.homeEnd(nt - 1) == chunks;
#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num(), here = omp_get_num_threads();
    const bool own_run = homes && here == nt;
    const std::size_t c0 = own_run ? schedule.homeBegin(t) : chunks * t / here,
                      c1 = own_run ? schedule.homeEnd(t) : chunks * (t + 1) / here;
    for (std::size_t c = c0; c < c1; ++c) contacts(c, list, s, contact_scratch_[t], lists[c]);
  }
}

void ForcePass::contacts(std::size_t c, const NeighbourList& list, const PassSpheres& s, Scratch& scratch,
                         ContactList& out) const {
  out.clear();
  const Domain& d = domain_;
  const Particles& p = s.p;
  // r_c = r_j + R_j n with n = (r_i - r_j)/|r_i - r_j| = -n_ij (paper Sec. II)
  auto add = [&](const Vec3& ri, const Vec3& on_j, const Vec3& n_ij, double R_j, const Vec3& force) {
    Vec3 point = on_j - R_j * n_ij;
    point.x = d.wrapX(point.x);
    point.z = d.wrapZ(point.z);
    out.push_back(ContactSample{point, force, ri - on_j});
  };
  if (!near_.hold()) {
    // right after a rebuild, before any force pass: every listed pair, one at a time
    for (std::size_t i = list.chunkBegin(c); i < list.chunkBegin(c + 1); ++i) {
      if (!s.active[i] || p.fixed[i]) continue;
      const Vec3 ri = p.position(i);
      forEachContactOf(i, list, p,
                       [&](const Touch& t) { add(ri, t.point_on_j, t.n_ij, t.R_j, forceOn(i, t, s).force_on_i); });
    }
    return;
  }
  // The near pairs of the last force pass hold every pair that touches now: the
  // positions have not moved since. Tested and put through the law a block at a time,
  // as in the force pass (with the present, full-step velocities); the contacts come
  // in the same order as above, each owner's pairs and then its base contact.
  ContactBlock& q = scratch.block;
  std::vector<std::uint32_t>& slot = scratch.slot;
  const double* R = p.radius.data();
  const std::int32_t *near_i = near_.first(), *near_j = near_.second();
  for (std::size_t i0 = list.chunkBegin(c); i0 < list.chunkBegin(c + 1); i0 += kOwnerBlock) {
    const std::size_t i1 = std::min(i0 + kOwnerBlock, list.chunkBegin(c + 1));
    const std::size_t b = list.begin(i0), e = near_.blockEnd(i0);
    q.reserve(e - b);  // room for every near pair: the compaction writes before it knows
    if (slot.size() < e - b) slot.resize(e - b);
    q.size = touchingNearPairs(PairPositions{s.centre, d.x_length, d.z_length}, near_i,
                               near_j, b, e, q, slot.data());
    gatherKinematics(BlockPairs{slot.data(), near_i, near_j, near_.gamma()}, R, s.motion, q);
    applyContactLaw(coefficients_, q);
    std::size_t h = 0;
    for (std::size_t i = i0; i < i1; ++i) {
      const Vec3 ri = p.position(i);
      for (; h < q.size && static_cast<std::size_t>(near_i[slot[h]]) == i; ++h) {
        const Vec3 sep{q.dx[h], q.dy[h], q.dz[h]};
        add(ri, ri + sep, (1.0 / std::sqrt(q.r2[h])) * sep, q.rj[h], Vec3{q.fx[h], q.fy[h], q.fz[h]});
      }
      if (!s.active[i] || p.fixed[i]) continue;
      if (const std::optional<Touch> t = baseTouch(i, p, ri)) add(ri, t->point_on_j, t->n_ij, 0.0, forceOn(i, *t, s).force_on_i);
    }
  }
}

}  // namespace dem
