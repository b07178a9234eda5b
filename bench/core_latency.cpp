#include "core_latency.hpp"

#include <omp.h>

#include <atomic>
#include <thread>

namespace bench {

double coreToCoreNanoseconds(long round_trips) {
  constexpr double kBudgetSeconds = 0.25;  // on a busy or single-core machine, stop early
  alignas(64) std::atomic<long> turn{0};   // even: thread 0 writes next, odd: thread 1
  alignas(64) std::atomic<long> end{2 * round_trips};
  double seconds = 0.0;
#pragma omp parallel num_threads(2)
  {
    const long me = omp_get_thread_num();
    if (omp_get_num_threads() == 2) {
#pragma omp barrier
      const double t0 = omp_get_wtime();
      for (long k = me; k < end.load(std::memory_order_acquire); k += 2) {
        // a thread sharing its core with the other must let it run
        for (long spins = 0; turn.load(std::memory_order_acquire) != k; ++spins)
          if (spins > 100000) std::this_thread::yield();
        // thread 0 ends the exchange after its budget: the next turn is the last
        if (me == 0 && (k & 1023) == 0 && omp_get_wtime() - t0 > kBudgetSeconds)
          end.store(k + 2, std::memory_order_release);
        turn.store(k + 1, std::memory_order_release);
      }
      if (me == 0) seconds = omp_get_wtime() - t0;
    }
  }
  return 1e9 * seconds / static_cast<double>(end.load());
}

}  // namespace bench
