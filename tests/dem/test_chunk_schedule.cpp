// The force pass's schedule: every chunk runs once, an odd chunk only after the even
// chunks beside it, with any number of threads, whatever their speeds; and the home
// runs follow the threads' speeds.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <memory>
#include <random>
#include <vector>

#include "dem/chunk_schedule.hpp"

using dem::ChunkSchedule;

namespace {

// Busy work for about `seconds`.
void spin(double seconds) {
  const double end = omp_get_wtime() + seconds;
  while (omp_get_wtime() < end) {
  }
}

std::vector<std::size_t> randomCost(std::size_t chunks, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> work(1, 20);
  std::vector<std::size_t> cost(chunks + 1, 0);
  for (std::size_t c = 0; c < chunks; ++c) cost[c + 1] = cost[c] + work(rng);
  return cost;
}

struct PassRecord {
  std::unique_ptr<std::atomic<int>[]> runs, done;
  std::atomic<int> order_violations{0};
  explicit PassRecord(std::size_t chunks)
      : runs(std::make_unique<std::atomic<int>[]>(chunks)), done(std::make_unique<std::atomic<int>[]>(chunks)) {}
};

// One pass with `threads` threads; thread `slow` takes `slowdown` times longer per unit.
void runPass(ChunkSchedule& schedule, const std::vector<std::size_t>& cost, int threads, PassRecord& rec,
             int slow = -1, double slowdown = 1.0) {
  const std::size_t chunks = cost.size() - 1;
  schedule.start(cost, threads);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    schedule.work(t, omp_get_num_threads(), [&](std::size_t c) {
      // an odd chunk writes to spheres the even chunks beside it write to: they must be done
      if (c % 2 == 1 && (!rec.done[c - 1].load() || (c + 1 < chunks && !rec.done[c + 1].load())))
        ++rec.order_violations;
      ++rec.runs[c];
      spin(2e-6 * static_cast<double>(cost[c + 1] - cost[c]) * (t == slow ? slowdown : 1.0));
      rec.done[c].store(1);
    });
  }
  schedule.finish();
}

}  // namespace

TEST(ChunkSchedule, EveryChunkRunsOnceAndOddChunksAfterTheirEvenNeighbours) {
  for (const std::size_t chunks : {2u, 3u, 17u, 40u}) {
    for (const int threads : {1, 2, 3, 4}) {
      ChunkSchedule schedule;
      const std::vector<std::size_t> cost = randomCost(chunks, static_cast<unsigned>(chunks * 10 + threads));
      for (int pass = 0; pass < 5; ++pass) {
        PassRecord rec(chunks);
        runPass(schedule, cost, threads, rec, /*slow=*/pass % threads, /*slowdown=*/3.0);
        for (std::size_t c = 0; c < chunks; ++c)
          ASSERT_EQ(rec.runs[c].load(), 1) << "chunk " << c << " of " << chunks << ", " << threads << " threads";
        EXPECT_EQ(rec.order_violations.load(), 0) << chunks << " chunks, " << threads << " threads";
      }
    }
  }
}

// A thread that has finished its home run takes chunks of the slow one's, and the
// home runs move toward the threads' speeds: the slow thread's share shrinks.
TEST(ChunkSchedule, TheFastThreadTakesOverAndTheSlowOnesShareShrinks) {
  const std::vector<std::size_t> cost = randomCost(40, 7);
  ChunkSchedule schedule;
  for (int pass = 0; pass < 150; ++pass) {
    PassRecord rec(40);
    runPass(schedule, cost, 2, rec, /*slow=*/0, /*slowdown=*/4.0);
    ASSERT_EQ(rec.order_violations.load(), 0);
  }
  EXPECT_GT(schedule.steals(), 0);
  EXPECT_LT(schedule.share(0), 0.45);  // even shares at the start; 0.2 at the rates' ratio
  EXPECT_NEAR(schedule.share(0) + schedule.share(1), 1.0, 1e-12);
}

// Fewer threads than planned (a nested or capped region): the ones there do it all.
TEST(ChunkSchedule, FewerThreadsThanPlannedStillRunEveryChunk) {
  const std::vector<std::size_t> cost = randomCost(17, 3);
  ChunkSchedule schedule;
  schedule.start(cost, 4);
  PassRecord rec(17);
#pragma omp parallel num_threads(2)
  {
    schedule.work(omp_get_thread_num(), omp_get_num_threads(), [&](std::size_t c) {
      if (c % 2 == 1 && (!rec.done[c - 1].load() || (c + 1 < 17 && !rec.done[c + 1].load()))) ++rec.order_violations;
      ++rec.runs[c];
      rec.done[c].store(1);
    });
  }
  schedule.finish();
  for (std::size_t c = 0; c < 17; ++c) EXPECT_EQ(rec.runs[c].load(), 1) << c;
  EXPECT_EQ(rec.order_violations.load(), 0);
}
