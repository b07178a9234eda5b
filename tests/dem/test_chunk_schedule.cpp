// The force pass's schedule: every chunk runs once, an odd chunk only after the even
// chunks beside it, with any number of threads, whatever their speeds; a thread held up
// has its run taken over; and the home runs follow the threads' speeds, measured on
// clocks the test advances, so a busy host cannot change what the tests see.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <random>
#include <thread>
#include <vector>

#include "dem/chunk_schedule.hpp"

using dem::ChunkSchedule;

namespace {

// Busy work for about `seconds`: real speeds that differ, for the tests of order.
void spin(double seconds) {
  const double end = omp_get_wtime() + seconds;
  while (omp_get_wtime() < end) {
  }
}

// Each thread's own clock, which only the work it is given advances: the schedule
// measures exactly the speeds a test sets.
thread_local double virtual_seconds = 0.0;
double virtualClock() { return virtual_seconds; }

// Spins until `ready()`; false after 30 s, which only a schedule that never lets it
// happen takes (the test then fails instead of hanging).
template <typename Ready>
bool waitFor(Ready&& ready) {
  const double give_up = omp_get_wtime() + 30.0;
  while (!ready()) {
    if (omp_get_wtime() > give_up) return false;
    std::this_thread::yield();
  }
  return true;
}

// Holds each thread in its first chunk until every thread of the team has one, so that
// every thread does some of the work and has a speed to measure.
struct Meeting {
  std::atomic<int> arrived{0};
  std::atomic<bool> failed{false};
  void arrive(int team) {
    ++arrived;
    if (!waitFor([&] { return arrived.load() >= team; })) failed = true;
  }
};

// The gate of a pass started by start(), a run of one step: never asked.
bool singlePass(long) { return true; }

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
  int team = 0;  // the threads that turned up
  Meeting meeting;
  explicit PassRecord(std::size_t chunks)
      : runs(std::make_unique<std::atomic<int>[]>(chunks)), done(std::make_unique<std::atomic<int>[]>(chunks)) {}
};

// One pass with `threads` threads; thread `slow` takes `slowdown` times longer per unit,
// on the wall clock and on its virtual one. With `meet`, see Meeting.
void runPass(ChunkSchedule& schedule, const std::vector<std::size_t>& cost, int threads, PassRecord& rec,
             int slow = -1, double slowdown = 1.0, bool meet = false) {
  const std::size_t chunks = cost.size() - 1;
  schedule.start(cost, threads);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), team = omp_get_num_threads();
    if (t == 0) rec.team = team;
    bool first = true;
    schedule.workSteps(t, team, [&](std::size_t c, long) {
      if (meet && first) rec.meeting.arrive(team);
      first = false;
      // an odd chunk writes to spheres the even chunks beside it write to: they must be done
      if (c % 2 == 1 && (!rec.done[c - 1].load() || (c + 1 < chunks && !rec.done[c + 1].load())))
        ++rec.order_violations;
      ++rec.runs[c];
      const double units = static_cast<double>(cost[c + 1] - cost[c]) * (t == slow ? slowdown : 1.0);
      spin(2e-6 * units);
      virtual_seconds += units;
      rec.done[c].store(1);
    }, singlePass);
  }
  schedule.finishSteps();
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

// Passes on the threads' virtual clocks, thread 0 four times slower per unit of counted
// work: its part of the summed speed is (1/4) / (1/4 + 1) = 0.2, and each pass moves its
// share a twentieth of the way there from where it was (even, 0.5, at the start).
TEST(ChunkSchedule, TheSharesMoveTowardTheThreadsSpeeds) {
  const std::vector<std::size_t> cost = randomCost(40, 7);
  ChunkSchedule schedule(&virtualClock);
  const int passes = 60;
  for (int pass = 0; pass < passes; ++pass) {
    PassRecord rec(40);
    runPass(schedule, cost, 2, rec, /*slow=*/0, /*slowdown=*/4.0, /*meet=*/true);
    ASSERT_EQ(rec.team, 2);
    ASSERT_FALSE(rec.meeting.failed.load());
    ASSERT_EQ(rec.order_violations.load(), 0);
  }
  // share_n = 0.2 + (0.5 - 0.2) 0.95^n
  EXPECT_NEAR(schedule.share(0), 0.2 + 0.3 * std::pow(0.95, passes), 1e-9);
  EXPECT_NEAR(schedule.share(0) + schedule.share(1), 1.0, 1e-12);
  // Thread 0's home run is then the chunks up to the first prefix sum at or above its
  // share of the total: past it by less than one chunk's cost (at most 20).
  schedule.start(cost, 2);
  const double home = static_cast<double>(cost[schedule.homeEnd(0)] - cost[schedule.homeBegin(0)]);
  const double due = schedule.share(0) * static_cast<double>(cost.back());
  EXPECT_EQ(schedule.homeBegin(0), 0u);
  EXPECT_GE(home, due);
  EXPECT_LT(home, due + 20.0);
  EXPECT_EQ(schedule.homeBegin(1), schedule.homeEnd(0));
  EXPECT_EQ(schedule.homeEnd(1), 40u);
}

// A thread held up in its first chunk (the host took its core): the other, done with its
// own run, takes the held one's from the end that one gets to last instead of waiting.
TEST(ChunkSchedule, TheRunOfAThreadHeldUpIsTakenOver) {
  const std::vector<std::size_t> cost = randomCost(40, 7);
  ChunkSchedule schedule;
  schedule.start(cost, 2);
  const std::size_t end0 = schedule.homeEnd(0);  // thread 0 runs [0, end0), ascending
  PassRecord rec(40);
  std::vector<int> ran_by(40, -1);
  std::atomic<int> taken_from_0{0};
  std::atomic<bool> gave_up{false};
#pragma omp parallel num_threads(2)
  {
    const int t = omp_get_thread_num(), team = omp_get_num_threads();
    if (t == 0) rec.team = team;
    bool first = true;
    schedule.workSteps(t, team, [&](std::size_t c, long) {
      if (t == 0 && first && team == 2 && !waitFor([&] { return taken_from_0.load() > 0; })) gave_up = true;
      first = false;
      if (c % 2 == 1 && (!rec.done[c - 1].load() || (c + 1 < 40 && !rec.done[c + 1].load()))) ++rec.order_violations;
      ++rec.runs[c];
      ran_by[c] = t;
      rec.done[c].store(1);
      if (t == 1 && c < end0) ++taken_from_0;
    }, singlePass);
  }
  schedule.finishSteps();
  ASSERT_EQ(rec.team, 2);
  EXPECT_FALSE(gave_up.load()) << "thread 1 took nothing of thread 0's run";
  for (std::size_t c = 0; c < 40; ++c) EXPECT_EQ(rec.runs[c].load(), 1) << c;
  EXPECT_EQ(rec.order_violations.load(), 0);
  EXPECT_GT(schedule.steals(), 0);
  const std::size_t last_even = (end0 - 1) % 2 == 0 ? end0 - 1 : end0 - 2;
  EXPECT_EQ(ran_by[last_even], 1) << "taken from the far end of thread 0's run";
}

// Fewer threads than planned (a nested or capped region): the ones there do it all.
TEST(ChunkSchedule, FewerThreadsThanPlannedStillRunEveryChunk) {
  const std::vector<std::size_t> cost = randomCost(17, 3);
  ChunkSchedule schedule;
  schedule.start(cost, 4);
  PassRecord rec(17);
#pragma omp parallel num_threads(2)
  {
    schedule.workSteps(omp_get_thread_num(), omp_get_num_threads(), [&](std::size_t c, long) {
      if (c % 2 == 1 && (!rec.done[c - 1].load() || (c + 1 < 17 && !rec.done[c + 1].load()))) ++rec.order_violations;
      ++rec.runs[c];
      rec.done[c].store(1);
    }, singlePass);
  }
  schedule.finishSteps();
  for (std::size_t c = 0; c < 17; ++c) EXPECT_EQ(rec.runs[c].load(), 1) << c;
  EXPECT_EQ(rec.order_violations.load(), 0);
}

namespace {

// What a run of steps did, per chunk: the steps it has run (its next step's index).
struct StepsRecord {
  std::size_t chunks;
  std::unique_ptr<std::atomic<long>[]> steps_run;
  std::unique_ptr<std::atomic<int>[]> gate_calls;
  std::atomic<long> last_open_gate{0};
  std::atomic<int> violations{0}, after_closed_gate{0};
  int team = 0;  // the threads that turned up
  Meeting meeting;
  StepsRecord(std::size_t n, long steps)
      : chunks(n),
        steps_run(std::make_unique<std::atomic<long>[]>(n)),
        gate_calls(std::make_unique<std::atomic<int>[]>(steps + 1)) {}
  long run(std::size_t c) const { return steps_run[c].load(); }
};

// A run of `steps` steps; gate(k) closes at step close_at (never if < 0); `slow`,
// `slowdown` and `meet` as in runPass. Each task checks what the run promises before it
// runs: its own step before, and the chunks whose spheres it reads or writes.
void runSteps(ChunkSchedule& schedule, const std::vector<std::size_t>& cost, int threads, long steps,
              StepsRecord& rec, long close_at = -1, int slow = -1, double slowdown = 1.0, bool meet = false) {
  const std::size_t chunks = cost.size() - 1;
  schedule.startSteps(cost, threads, steps);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), team = omp_get_num_threads();
    if (t == 0) rec.team = team;
    bool first = true;
    schedule.workSteps(
        t, team,
        [&](std::size_t c, long k) {
          if (meet && first) rec.meeting.arrive(team);
          first = false;
          bool ok = rec.run(c) == k;  // step k - 1 done, step k not yet: once per step, in order
          if (c % 2 == 1) {
            // both even neighbours of this step done, and the step's gate passed
            ok = ok && rec.run(c - 1) >= k + 1 && (c + 1 >= chunks || rec.run(c + 1) >= k + 1);
            ok = ok && rec.last_open_gate.load() >= k;
          } else if (k > 0) {
            // the odd chunks that finish chunks c and c + 1 in step k - 1
            ok = ok && rec.run(c == 0 ? 1 : c - 1) >= k && (c + 1 >= chunks || rec.run(c + 1) >= k);
          }
          if (!ok) ++rec.violations;
          if (close_at >= 0 && k >= close_at) ++rec.after_closed_gate;
          const double units = static_cast<double>(cost[c + 1] - cost[c]) * (t == slow ? slowdown : 1.0);
          spin(1e-6 * units);
          virtual_seconds += units;
          rec.steps_run[c].store(k + 1);
        },
        [&](long k) {
          ++rec.gate_calls[k];
          // every odd chunk of step k - 1 done
          for (std::size_t c = 1; c < chunks; c += 2)
            if (rec.run(c) < k) ++rec.violations;
          if (k == close_at) return false;
          rec.last_open_gate.store(k);
          return true;
        });
  }
  schedule.finishSteps();
}

}  // namespace

// A run of steps: every chunk once per step; an even chunk only after the odd chunks
// that finished its spheres in the step before, an odd one after its even neighbours
// and its step's gate; each gate once, after the step before is done. With threads of
// unequal speeds some run ahead into the next step (and take chunks of the other's run).
TEST(ChunkSchedule, ARunOfStepsKeepsEveryChunksOrderAcrossSteps) {
  for (const std::size_t chunks : {2u, 3u, 17u, 40u}) {
    for (const int threads : {1, 2, 3, 4}) {
      ChunkSchedule schedule;
      const std::vector<std::size_t> cost = randomCost(chunks, static_cast<unsigned>(chunks * 7 + threads));
      for (int run = 0; run < 3; ++run) {
        const long steps = 25;
        StepsRecord rec(chunks, steps);
        runSteps(schedule, cost, threads, steps, rec, /*close_at=*/-1, /*slow=*/run % threads, /*slowdown=*/3.0);
        EXPECT_EQ(rec.violations.load(), 0) << chunks << " chunks, " << threads << " threads";
        EXPECT_EQ(schedule.completedSteps(), steps);
        for (std::size_t c = 0; c < chunks; ++c) ASSERT_EQ(rec.run(c), steps) << "chunk " << c;
        for (long k = 1; k < steps; ++k) ASSERT_EQ(rec.gate_calls[k].load(), 1) << "gate of step " << k;
        EXPECT_EQ(rec.gate_calls[0].load(), 0) << "step 0's gate is the caller's";
      }
    }
  }
}

// A gate that closes ends the run: no odd chunk of its step runs, nothing of the steps
// after it, and the even chunks that ran ahead of it are the ones reported to undo.
TEST(ChunkSchedule, AClosedGateEndsTheRunAndNamesTheChunksThatRanAhead) {
  for (const int threads : {1, 2, 3}) {
    const std::size_t chunks = 17;
    const std::vector<std::size_t> cost = randomCost(chunks, 11);
    ChunkSchedule schedule;
    const long steps = 20, close_at = 7;
    StepsRecord rec(chunks, steps);
    runSteps(schedule, cost, threads, steps, rec, close_at, /*slow=*/0, /*slowdown=*/3.0);
    EXPECT_EQ(rec.violations.load(), 0);
    EXPECT_EQ(schedule.completedSteps(), close_at);
    for (std::size_t c = 0; c < chunks; ++c) {
      if (c % 2 == 1) EXPECT_EQ(rec.run(c), close_at) << "odd chunk " << c << " past the closed gate";
      else EXPECT_LE(rec.run(c), close_at + 1) << "even chunk " << c << " two steps on";
      EXPECT_EQ(schedule.ranAfterClosedGate(c), rec.run(c) == close_at + 1) << "chunk " << c;
    }
    EXPECT_EQ(rec.gate_calls[close_at].load(), 1);
    EXPECT_EQ(rec.gate_calls[close_at + 1].load(), 0);
    // the next run starts afresh
    StepsRecord next(chunks, 5);
    for (std::size_t c = 0; c < chunks; ++c) next.steps_run[c].store(0);
    runSteps(schedule, cost, threads, 5, next);
    EXPECT_EQ(next.violations.load(), 0);
    for (std::size_t c = 0; c < chunks; ++c) EXPECT_EQ(next.run(c), 5) << c;
  }
}

// Over runs of steps the shares follow the threads' speeds as over single passes, on
// the virtual clocks: a run of 20 steps moves a share as 20 passes do, so after 3 runs
// thread 0's is 0.2 + (0.5 - 0.2) 0.95^60 (TheSharesMoveTowardTheThreadsSpeeds).
TEST(ChunkSchedule, RunsOfStepsMoveTheSharesTowardTheThreadsSpeeds) {
  const std::vector<std::size_t> cost = randomCost(40, 5);
  ChunkSchedule schedule(&virtualClock);
  const long runs = 3, steps = 20;
  for (long run = 0; run < runs; ++run) {
    StepsRecord rec(40, steps);
    runSteps(schedule, cost, 2, steps, rec, /*close_at=*/-1, /*slow=*/0, /*slowdown=*/4.0, /*meet=*/true);
    ASSERT_EQ(rec.team, 2);
    ASSERT_FALSE(rec.meeting.failed.load());
    ASSERT_EQ(rec.violations.load(), 0);
    ASSERT_EQ(schedule.completedSteps(), steps);
  }
  EXPECT_NEAR(schedule.share(0), 0.2 + 0.3 * std::pow(0.95, runs * steps), 1e-9);
  EXPECT_NEAR(schedule.share(0) + schedule.share(1), 1.0, 1e-12);
  EXPECT_EQ(schedule.passes(), runs * steps);
  EXPECT_EQ(schedule.regions(), runs);
}
