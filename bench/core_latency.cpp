#include "core_latency.hpp"

#include <omp.h>

#include <atomic>

namespace bench {

double coreToCoreNanoseconds(long round_trips) {
  alignas(64) std::atomic<long> turn{0};  // even: thread 0 writes next, odd: thread 1
  double seconds = 0.0;
#pragma omp parallel num_threads(2)
  {
    const long me = omp_get_thread_num();
    if (omp_get_num_threads() == 2) {
#pragma omp barrier
      const double t0 = omp_get_wtime();
      for (long k = me; k < 2 * round_trips; k += 2) {
        while (turn.load(std::memory_order_acquire) != k) {
        }
        turn.store(k + 1, std::memory_order_release);
      }
      if (me == 0) seconds = omp_get_wtime() - t0;
    }
  }
  return 1e9 * seconds / (2.0 * static_cast<double>(round_trips));
}

}  // namespace bench
