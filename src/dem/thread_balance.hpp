// How the force pass shares its chunks among threads. Each thread takes a contiguous
// run of chunks whose counted work (listed pairs, contacts, spheres) is its share; the
// shares follow the times the threads took in the last steps, since the count is only
// a model of the work and the cores need not be equally fast. Only the split of the
// work depends on these times, never the result: a chunk gives the same sums whichever
// thread runs it.
#pragma once
#include <algorithm>
#include <vector>

namespace dem {

class ThreadBalance {
 public:
  void resize(int threads) {
    if (static_cast<int>(share_[0].size()) == threads) return;
    for (int p = 0; p < 2; ++p) {
      share_[p].assign(threads, 1.0 / threads);
      seconds_[p].assign(threads, 0.0);
    }
  }
  // Thread t's times in the two phases of one force pass.
  void record(int t, double even_seconds, double odd_seconds) {
    seconds_[0][t] = even_seconds;
    seconds_[1][t] = odd_seconds;
  }
  // Moves each share a fraction of the way to the one that would have made the last
  // pass even: slow enough to ride over the noise of a shared machine.
  void update() {
    for (int p = 0; p < 2; ++p) {
      const std::size_t n = share_[p].size();
      if (n < 2) continue;
      const double slowest = *std::max_element(seconds_[p].begin(), seconds_[p].end());
      for (double s : seconds_[p]) idle_seconds_[p] += slowest - s;
      if (p == 0) ++passes_;
      double rate_sum = 0.0;  // work per second of each thread
      std::vector<double> rate(n);
      for (std::size_t t = 0; t < n; ++t) {
        rate[t] = seconds_[p][t] > 0.0 ? share_[p][t] / seconds_[p][t] : 0.0;
        rate_sum += rate[t];
      }
      if (!(rate_sum > 0.0)) continue;
      double total = 0.0;
      for (std::size_t t = 0; t < n; ++t) {
        share_[p][t] = (1.0 - kGain) * share_[p][t] + kGain * rate[t] / rate_sum;
        share_[p][t] = std::max(share_[p][t], 0.1 / n);
        total += share_[p][t];
      }
      for (double& s : share_[p]) s /= total;
    }
  }
  int threads() const { return static_cast<int>(share_[0].size()); }
  double share(int phase, int t) const { return share_[phase][t]; }
  double seconds(int phase, int t) const { return seconds_[phase][t]; }
  // The threads' summed time waiting for the slowest one at the end of the phase,
  // over all passes so far, and the passes counted.
  double idleSeconds(int phase) const { return idle_seconds_[phase]; }
  long passes() const { return passes_; }
  // The fraction of the phase's work that threads 0 .. k-1 take.
  double shareBefore(int phase, int k, int threads) const {
    if (static_cast<int>(share_[phase].size()) != threads) return static_cast<double>(k) / threads;
    double sum = 0.0;
    for (int t = 0; t < k; ++t) sum += share_[phase][t];
    return sum;
  }

 private:
  static constexpr double kGain = 0.05;
  std::vector<double> share_[2], seconds_[2];
  double idle_seconds_[2] = {0.0, 0.0};
  long passes_ = 0;
};

}  // namespace dem
