// Which thread runs which chunk of a force pass, or of a run of steps, decided while it
// runs: no barrier between the phases or the steps, a thread done with its home run takes
// what is left of the others', and the home runs follow the threads' measured speeds.
// Which thread runs a chunk never changes its result. The design: src/dem/README.md.
#pragma once
#include <omp.h>
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

namespace dem {

class ChunkSchedule {
 public:
  // The clock the threads' speeds are measured by: the wall clock, or a test's own, so
  // that the balancing can be checked on speeds the test sets.
  using Clock = double (*)();
  ChunkSchedule() = default;
  explicit ChunkSchedule(Clock clock) : clock_(clock) {}
  // The flags belong to one pass: a copy starts with fresh ones (and the same clock).
  ChunkSchedule(const ChunkSchedule& other) : clock_(other.clock_) {}
  ChunkSchedule& operator=(const ChunkSchedule& other) {
    clock_ = other.clock_;
    return *this;
  }

  // Before a pass, outside its parallel region: cost holds the prefix sums of the
  // chunks' work (cost.size() = chunks + 1), threads the number that will work on it;
  // the home runs are set. A pass is a run of one step (startSteps).
  void start(const std::vector<std::size_t>& cost, int threads) {
    const std::size_t chunks = cost.size() - 1;
    if (chunks > capacity_) {
      capacity_ = chunks;
      flags_ = std::make_unique<Flags[]>(chunks);  // zero: claimed and done in no pass
      pass_ = 0;
    }
    chunks_ = chunks;
    ++pass_;
    cost_ = &cost;
    if (threads != threads_ || share_.size() != static_cast<std::size_t>(threads)) {
      threads_ = threads;
      share_.assign(threads, 1.0 / threads);
      per_thread_.assign(threads, PerThread{});
    }
    home_.assign(threads + 1, chunks);
    const double total = static_cast<double>(cost.back());
    double before = 0.0;
    for (int k = 0; k < threads; ++k) {
      home_[k] = static_cast<std::size_t>(std::lower_bound(cost.begin(), cost.end() - 1, total * before) - cost.begin());
      before += share_[k];
    }
    for (PerThread& p : per_thread_) p.units = 0.0, p.pass_wait = 0.0;
    // a single pass is a run of one step, whose gate is never asked
    first_ = pass_;
    steps_ = 1;
    odd_chunks_ = chunks_ / 2;
    odd_done_.store(0, std::memory_order_relaxed);
    gate_.store(first_, std::memory_order_relaxed);
    stopped_.store(false, std::memory_order_relaxed);
  }

  // Thread t's chunks [first, last): its home run.
  std::size_t homeBegin(int t) const { return home_[t]; }
  std::size_t homeEnd(int t) const { return home_[t + 1]; }

  // Before a run of at most `steps` steps, outside its parallel region: one pass per
  // step, with the home runs of start(). Step 0's gate is taken as open (the caller
  // checked it); the gate of step k > 0 is gate(k), called once by one thread.
  void startSteps(const std::vector<std::size_t>& cost, int threads, long steps) {
    start(cost, threads);
    steps_ = steps;
  }

  // Thread t's part of the run, inside the parallel region: run(c, k) for each chunk c
  // of step k it takes; gate(k) for the step after the last odd chunk it finishes, if
  // that was the step's last. Returns when every step is done or a gate has closed.
  // When fewer threads than planned turn up, the ones there sweep up the rest.
  template <typename Run, typename Gate>
  void workSteps(int t, int threads_here, Run&& run, Gate&& gate) {
    PerThread& me = per_thread_[t];
    me.begin = clock_();
    me.pass = pass_;
    for (long k = 0; k < steps_ && !stopped(); ++k) {
      const std::uint32_t stamp = first_ + static_cast<std::uint32_t>(k);
      auto take = [&](std::size_t c) {
        waitUntil(me, [&] { return readyAt(c, k) || stopped(); });
        if (stopped()) return;
        run(c, k);
        me.units += static_cast<double>((*cost_)[c + 1] - (*cost_)[c]);
        flags_[c].done.store(stamp, std::memory_order_release);
        if (c % 2 == 0) return;
        const long odd_done = odd_done_.fetch_add(1, std::memory_order_acq_rel) + 1;
        if (odd_done != (k + 1) * static_cast<long>(odd_chunks_) || k + 1 >= steps_) return;
        if (gate(k + 1))
          gate_.store(stamp + 1, std::memory_order_release);
        else
          stopped_.store(true, std::memory_order_release);
      };
      for (int parity = 0; parity < 2 && !stopped(); ++parity) {
        if (parity == 1) {
          waitUntil(me, [&] { return gate_.load(std::memory_order_acquire) >= stamp || stopped(); });
          if (stopped()) break;
        }
        // its own home run, and those of threads that did not turn up
        for (int u = t; u < threads_ && !stopped(); u += threads_here) {
          const RunOrder mine = runOf(u, parity);
          for (std::size_t n = 0; n < mine.count && !stopped(); ++n)
            if (const std::size_t c = mine.at(n); claim(c, stamp)) take(c);
        }
        // the others' runs from the ends they get to last, while the chunks there are
        // free and ready
        for (int d = 1; d < threads_ && !stopped(); ++d) {
          const RunOrder theirs = runOf((t + d) % threads_, parity);
          for (std::size_t n = theirs.count; n-- > 0 && !stopped();) {
            const std::size_t c = theirs.at(n);
            if (!readyAt(c, k) || !claim(c, stamp)) break;
            take(c);
            ++me.steals;
          }
        }
      }
    }
    me.end = clock_();
    me.busy_seconds += me.end - me.begin;
  }

  // After the run, outside its parallel region: the steps it completed, and whether
  // chunk c ran in the step whose gate closed (its work is to be thrown away).
  long completedSteps() const {
    return stopped_.load(std::memory_order_relaxed) ? static_cast<long>(gate_.load() - first_) + 1 : steps_;
  }
  bool ranAfterClosedGate(std::size_t c) const {
    return stopped_.load(std::memory_order_relaxed) &&
           flags_[c].done.load(std::memory_order_relaxed) == first_ + static_cast<std::uint32_t>(completedSteps());
  }
  // After the run, outside its parallel region: the statistics, and each share moved
  // a fraction of the way to the thread's part of the summed speed (counted work per
  // second working), once per step completed: slow enough to ride over the noise of a
  // shared machine.
  void finishSteps() {
    const long steps = completedSteps();
    account(1.0 - std::pow(1.0 - kGain, static_cast<double>(std::max(1L, steps))), steps);
    pass_ = first_ + static_cast<std::uint32_t>(steps);  // the closed step's stamps are spent too
  }

  // For the benchmark, summed over threads and passes so far: chunks taken from
  // another thread's run, seconds a chunk waited for the chunks it needs (or for its
  // step's gate), seconds a thread waited at the end of the pass (or the run of steps)
  // for the last one; and the passes.
  long steals() const {
    long s = 0;
    for (const PerThread& p : per_thread_) s += p.steals;
    return s;
  }
  double waitSeconds() const {
    double s = 0.0;
    for (const PerThread& p : per_thread_) s += p.wait_seconds;
    return s;
  }
  double idleSeconds() const { return idle_seconds_; }
  // seconds from a thread's start of the pass to its end, waits included
  double busySeconds() const {
    double s = 0.0;
    for (const PerThread& p : per_thread_) s += p.busy_seconds;
    return s;
  }
  double share(int t) const { return share_[t]; }  // of the counted work, thread t's home run
  long passes() const { return passes_; }
  long regions() const { return regions_; }  // parallel regions: a single pass, or a run of steps
  int threads() const { return threads_; }

 private:
  // One cache line per chunk: a flag one thread polls is not one another writes.
  struct alignas(64) Flags {
    std::atomic<std::uint32_t> claimed{0}, done{0};  // the last pass that claimed it, finished it
  };
  struct alignas(64) PerThread {
    long steals = 0;                                 // over all passes
    double wait_seconds = 0.0, busy_seconds = 0.0;  // over all passes
    double begin = 0.0, end = 0.0, pass_wait = 0.0, units = 0.0;  // this pass
    std::uint32_t pass = 0;                                        // the last it worked in
  };
  static constexpr double kGain = 0.05;

  // The chunks of one parity in thread t's home run, in the order it takes them: the
  // even threads ascending, the odd ones descending, so that two neighbouring runs
  // end at the boundary between them and what one thread takes of the other's run
  // lies next to its own (its particles are partly in its cache already).
  struct RunOrder {
    std::size_t first = 0, count = 0;
    bool ascending = true;
    std::size_t at(std::size_t k) const { return ascending ? first + 2 * k : first - 2 * k; }
  };
  RunOrder runOf(int t, int parity) const {
    const std::size_t b = home_[t] + ((home_[t] + parity) & 1), e = home_[t + 1];
    if (b >= e) return {};
    const std::size_t count = (e - 1 - b) / 2 + 1;
    if (t % 2 == 0) return {b, count, true};
    return {b + 2 * (count - 1), count, false};
  }
  // The statistics of `passes` passes ending now, and each share moved by `gain`.
  void account(double gain, long passes) {
    double last = 0.0, rate_sum = 0.0;
    std::vector<double>& rate = rate_;
    rate.assign(threads_, 0.0);
    for (int t = 0; t < threads_; ++t) {
      const PerThread& p = per_thread_[t];
      if (p.pass != pass_) continue;  // did not turn up: its share shrinks
      last = std::max(last, p.end);
      const double working = p.end - p.begin - p.pass_wait;
      rate[t] = working > 0.0 ? p.units / working : 0.0;
      rate_sum += rate[t];
    }
    for (int t = 0; t < threads_; ++t)
      if (per_thread_[t].pass == pass_) idle_seconds_ += last - per_thread_[t].end;
    passes_ += passes;
    ++regions_;
    if (threads_ < 2 || !(rate_sum > 0.0)) return;
    double total = 0.0;
    for (int t = 0; t < threads_; ++t) {
      share_[t] = std::max((1.0 - gain) * share_[t] + gain * rate[t] / rate_sum, 0.1 / threads_);
      total += share_[t];
    }
    for (double& s : share_) s /= total;
  }
  // Chunk c's claim for the pass (or step) `stamp`: one thread gets it. The stamps only
  // grow: a thread a step behind must not take a chunk another has claimed for the
  // next step already.
  bool claim(std::size_t c, std::uint32_t stamp) {
    std::uint32_t was = flags_[c].claimed.load(std::memory_order_relaxed);
    while (was < stamp)
      if (flags_[c].claimed.compare_exchange_weak(was, stamp, std::memory_order_acq_rel)) return true;
    return false;
  }
  bool doneBy(std::size_t c, std::uint32_t stamp) const {
    return flags_[c].done.load(std::memory_order_acquire) >= stamp;  // the stamps only grow
  }
  // Step k's chunk c may run (its odd chunks also wait for the step's gate).
  bool readyAt(std::size_t c, long k) const {
    const std::uint32_t stamp = first_ + static_cast<std::uint32_t>(k);
    if (c % 2 == 1) return doneBy(c - 1, stamp) && (c + 1 >= chunks_ || doneBy(c + 1, stamp));
    if (k == 0 || chunks_ < 2) return true;  // the steps before the run are all done
    // the odd chunks that finish chunks c and c + 1 in step k - 1
    return doneBy(c == 0 ? 1 : c - 1, stamp - 1) && (c + 1 >= chunks_ || doneBy(c + 1, stamp - 1));
  }
  bool stopped() const { return stopped_.load(std::memory_order_acquire); }
  template <typename Until>
  void waitUntil(PerThread& me, Until&& until) {
    if (until()) return;
    const double t0 = clock_();
    for (int k = 0; !until(); ++k) {
      if (k < 2000) {
#if defined(__x86_64__) || defined(__i386__)
        _mm_pause();
#endif
      } else {
        std::this_thread::yield();  // more threads than cores: let the one it waits for run
      }
    }
    const double waited = clock_() - t0;
    me.wait_seconds += waited;
    me.pass_wait += waited;
  }

  Clock clock_ = &omp_get_wtime;
  std::unique_ptr<Flags[]> flags_;
  std::size_t capacity_ = 0, chunks_ = 0;
  std::uint32_t pass_ = 0;
  // a run of steps: step k's stamp is first_ + k; gate_ the stamp of the last step whose
  // odd chunks may run; the odd chunks done in the run so far
  std::uint32_t first_ = 0;
  long steps_ = 0;
  std::size_t odd_chunks_ = 0;
  std::atomic<long> odd_done_{0};
  std::atomic<std::uint32_t> gate_{0};
  std::atomic<bool> stopped_{false};
  int threads_ = 0;
  std::vector<std::size_t> home_ = {0, 0};
  const std::vector<std::size_t>* cost_ = nullptr;
  std::vector<double> share_, rate_;
  std::vector<PerThread> per_thread_;
  double idle_seconds_ = 0.0;
  long passes_ = 0, regions_ = 0;
};

}  // namespace dem
