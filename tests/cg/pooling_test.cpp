#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>

#include "cg/moments.hpp"
#include "particle_batch.hpp"

namespace {

cg_test::ParticleBatch randomBatch(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> x(-16.0, 16.0), y(-1.0, 6.0), z(0.0, 8.0), c(-1.0, 1.0),
      r(0.45, 0.55);
  cg_test::ParticleBatch batch;
  for (int k = 0; k < n; ++k) {
    const double radius = r(rng);
    batch.add(x(rng), y(rng), z(rng), c(rng), c(rng), c(rng), radius,
              radius * radius * radius * 4.18879020478639);
  }
  return batch;
}

dem::ContactList randomContacts(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> x(-15.0, 15.0), y(0.0, 5.0), z(0.0, 8.0), f(-2.0, 2.0);
  dem::ContactList list;
  for (int k = 0; k < n; ++k)
    list.push_back({{x(rng), y(rng), z(rng)}, {f(rng), f(rng), f(rng)}, {f(rng), f(rng), f(rng)}});
  return list;
}

}  // namespace

TEST(Pooling, TwoBatchesInOneAccumulatorEqualTheMergeOfTwo) {
  // Overlapping boxes (h = 0.5, w = 1): the general membership path.
  const cg::BoxGrid grid({-15.0, 60, 0.5, 1.0, true}, {0.0, 10, 0.5, 1.0, false},
                         {0.0, 16, 0.5, 1.0, true});
  std::mt19937_64 rng(5);
  cg::MomentAccumulator together(grid), first(grid), second(grid);
  for (int s = 0; s < 5; ++s) {
    const auto batch = randomBatch(rng, 300);
    const auto contacts = randomContacts(rng, 200);
    batch.addTo(together);
    together.addContacts(contacts);
    together.endSample();
    cg::MomentAccumulator& part = s < 2 ? first : second;
    batch.addTo(part);
    part.addContacts(contacts);
    part.endSample();
  }
  first.merge(second);
  EXPECT_EQ(first.samples(), 5u);  // 2 + 3
  ASSERT_EQ(first.sums().size(), together.sums().size());
  double largest = 0.0;
  for (std::size_t k = 0; k < together.sums().size(); ++k) {
    EXPECT_NEAR(first.sums()[k], together.sums()[k], 1e-11 * (1.0 + std::abs(together.sums()[k])));
    largest = std::max(largest, std::abs(together.sums()[k]));
  }
  EXPECT_GT(largest, 1.0);  // something was accumulated
}

TEST(Pooling, TiledSumsAreTheSameBitForBitThroughBatchesReadsAndARestore) {
  // h = w = 1: the tiled path, whose contact sums live apart until sums() is asked for.
  const cg::BoxGrid grid({-16.0, 32, 1.0, 1.0, true}, {0.0, 6, 1.0, 1.0, false}, {0.0, 8, 1.0, 1.0, true});
  std::mt19937_64 rng(9);
  std::vector<cg_test::ParticleBatch> batches;
  std::vector<dem::ContactList> contacts;
  for (int s = 0; s < 4; ++s) {
    batches.push_back(randomBatch(rng, 400));
    contacts.push_back(randomContacts(rng, 600));
  }
  // straight through, each sample's contacts in one call, sums() never asked in between
  cg::MomentAccumulator straight(grid);
  for (int s = 0; s < 4; ++s) {
    batches[s].addTo(straight);
    straight.addContacts(contacts[s]);
    straight.endSample();
  }
  // the contacts in uneven batches, sums() read after every sample, and the first two
  // samples' sums restored into a fresh accumulator that does the last two
  cg::MomentAccumulator first_half(grid), resumed(grid);
  for (int s = 0; s < 4; ++s) {
    cg::MomentAccumulator& acc = s < 2 ? first_half : resumed;
    if (s == 2) resumed.restore(first_half.sums(), first_half.samples());
    batches[s].addTo(acc);
    const dem::ContactList& list = contacts[s];
    for (std::size_t k = 0; k < list.size(); k += 1 + k % 97)
      acc.addContacts(list.data() + k, std::min<std::size_t>(1 + k % 97, list.size() - k));
    acc.endSample();
    ASSERT_EQ(acc.sums().size(), grid.boxCount() * cg::moment::kPerBox);
  }
  EXPECT_EQ(resumed.samples(), 4u);
  double contact_total = 0.0;
  for (std::size_t b = 0; b < grid.boxCount(); ++b)
    contact_total += straight.sums()[b * cg::moment::kPerBox + cg::moment::kContacts];
  EXPECT_GT(contact_total, 2000.0);  // most of the 2400 contacts fell in a box
  for (std::size_t k = 0; k < straight.sums().size(); ++k)
    ASSERT_EQ(resumed.sums()[k], straight.sums()[k]) << "slot " << k % cg::moment::kPerBox << " of box "
                                                     << k / cg::moment::kPerBox;
  // a merge adds the contact sums too: the two halves merged hold the same contacts
  cg::MomentAccumulator second_half(grid);
  for (int s = 2; s < 4; ++s) {
    batches[s].addTo(second_half);
    second_half.addContacts(contacts[s]);
    second_half.endSample();
  }
  first_half.merge(second_half);
  for (std::size_t b = 0; b < grid.boxCount(); ++b)
    for (std::size_t k = cg::moment::kForceBranch; k < cg::moment::kPerBox; ++k) {
      const double want = straight.sums()[b * cg::moment::kPerBox + k];
      EXPECT_NEAR(first_half.sums()[b * cg::moment::kPerBox + k], want, 1e-12 * (1.0 + std::abs(want)));
    }
}

// The tiled path shares a sample among the OpenMP threads: particles by runs of
// boxes, contacts by rows of boxes. Every box's sums must still run over its
// particles and contacts in their given order: the same bits on any thread count.
TEST(Pooling, TiledSumsAreTheSameBitForBitOnOneTwoAndThreeThreads) {
  const cg::BoxGrid grid({-16.0, 32, 1.0, 1.0, true}, {0.0, 6, 1.0, 1.0, false}, {0.0, 8, 1.0, 1.0, true});
  std::mt19937_64 rng(17);
  const auto batch = randomBatch(rng, 6000);
  // contacts in lists a layer of height each, as the engine's chunks come, with a few
  // strays (outside the grid, or in another list's layer)
  std::vector<dem::ContactList> lists(12);
  std::uniform_real_distribution<double> x(-16.0, 16.0), dy(0.0, 0.5), z(0.0, 8.0), f(-2.0, 2.0), u(0.0, 1.0);
  for (std::size_t l = 0; l < lists.size(); ++l)
    for (int k = 0; k < 700; ++k) {
      const double y = u(rng) < 0.05 ? 7.0 * u(rng) - 0.5 : 0.5 * static_cast<double>(l) + dy(rng);
      lists[l].push_back({{x(rng), y, z(rng)}, {f(rng), f(rng), f(rng)}, {f(rng), f(rng), f(rng)}});
    }
  auto sums = [&](int threads) {
    omp_set_num_threads(threads);
    cg::MomentAccumulator acc(grid);
    for (int s = 0; s < 2; ++s) {
      batch.addTo(acc);
      acc.addContactLists(lists);
      acc.endSample();
    }
    return acc.sums();
  };
  const std::vector<double> one = sums(1), two = sums(2), three = sums(3);
  omp_set_num_threads(2);
  double contacts = 0.0, count = 0.0;
  for (std::size_t b = 0; b < grid.boxCount(); ++b) {
    contacts += one[b * cg::moment::kPerBox + cg::moment::kContacts];
    count += one[b * cg::moment::kPerBox + cg::moment::kCount];
  }
  EXPECT_GT(contacts, 2 * 8000.0);  // most of the 2 x 8400 contacts fell in a box
  EXPECT_GT(count, 2 * 4000.0);     // and of the 2 x 6000 particles
  for (const std::vector<double>* other : {&two, &three})
    for (std::size_t k = 0; k < one.size(); ++k)
      ASSERT_EQ((*other)[k], one[k]) << "slot " << k % cg::moment::kPerBox << " of box " << k / cg::moment::kPerBox;
}

// The engine's arrays are passed whole, with a mask of the mobile particles: the
// sums must be those of the masked-in particles alone, bit for bit, on both paths.
TEST(Pooling, AMaskAddsExactlyTheParticlesItKeeps) {
  const cg::BoxGrid tiled({-16.0, 32, 1.0, 1.0, true}, {0.0, 6, 1.0, 1.0, false}, {0.0, 8, 1.0, 1.0, true});
  const cg::BoxGrid overlapping({-15.0, 60, 0.5, 1.0, true}, {0.0, 10, 0.5, 1.0, false}, {0.0, 16, 0.5, 1.0, true});
  std::mt19937_64 rng(23);
  const auto all = randomBatch(rng, 5000);
  std::vector<std::uint8_t> keep(all.size());
  cg_test::ParticleBatch kept;
  for (std::size_t j = 0; j < all.size(); ++j) {
    keep[j] = rng() % 3 != 0;
    if (keep[j]) kept.add(all.x[j], all.y[j], all.z[j], all.vx[j], all.vy[j], all.vz[j], all.radius[j], all.mass[j]);
  }
  for (const cg::BoxGrid* grid : {&tiled, &overlapping}) {
    cg::MomentAccumulator masked(*grid), plain(*grid), unmasked(*grid);
    masked.addParticles(all.size(), all.x.data(), all.y.data(), all.z.data(), all.vx.data(), all.vy.data(),
                        all.vz.data(), all.radius.data(), all.mass.data(), keep.data());
    kept.addTo(plain);
    all.addTo(unmasked);
    double count = 0.0, count_all = 0.0;
    for (std::size_t k = 0; k < plain.sums().size(); ++k) {
      ASSERT_EQ(masked.sums()[k], plain.sums()[k]) << "slot " << k % cg::moment::kPerBox;
      if (k % cg::moment::kPerBox == cg::moment::kCount) count += plain.sums()[k], count_all += unmasked.sums()[k];
    }
    EXPECT_GT(count, 0.5 * count_all);  // about two thirds kept
    EXPECT_LT(count, 0.8 * count_all);
  }
}

TEST(Pooling, MergeRejectsAnotherGridShape) {
  const cg::BoxGrid a({0.0, 2, 1.0, 1.0, false}, {0.0, 1, 1.0, 1.0, false},
                      {0.0, 1, 1.0, 1.0, false});
  const cg::BoxGrid b({0.0, 3, 1.0, 1.0, false}, {0.0, 1, 1.0, 1.0, false},
                      {0.0, 1, 1.0, 1.0, false});
  cg::MomentAccumulator acc_a(a);
  const cg::MomentAccumulator acc_b(b);
  EXPECT_THROW(acc_a.merge(acc_b), std::invalid_argument);
}

TEST(MomentNames, OneUniqueNamePerSlot) {
  const auto names = cg::momentNames();
  EXPECT_EQ(names.size(), cg::moment::kPerBox);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  EXPECT_EQ(names[cg::moment::kOffsetVelocity + 1], "dr_c_xy");  // first + 3 x 0 + 1
  EXPECT_EQ(names[cg::moment::kForceBranch + 3], "f_branch_yx"); // first + 3 x 1 + 0
}
