#include "continuum/solve_batch.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <thread>

namespace continuum {

std::vector<BinSolveOutcome> solveBinFlows(const std::vector<BinSolveJob>& jobs, int threads,
                                           const std::function<void(const BinSolveJob&, const BinSolveOutcome&)>& on_done) {
  if (threads < 1) throw std::invalid_argument("bin solves: threads = " + std::to_string(threads) + " must be >= 1");
  for (const BinSolveJob& job : jobs) {
    if (!job.law) throw std::invalid_argument("bin solves: job '" + job.label + "' has no law");
  }
  // Start order only (wall time): the finest grid first, else as given.
  std::vector<std::size_t> order(jobs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return jobs[a].settings.grid_spacing < jobs[b].settings.grid_spacing;
  });
  std::vector<BinSolveOutcome> outcomes(jobs.size());
  std::atomic<std::size_t> next{0};
  std::mutex report;
  auto work = [&] {
    for (std::size_t n = next++; n < order.size(); n = next++) {
      const std::size_t k = order[n];
      BinSolveOutcome out;
      const auto start = std::chrono::steady_clock::now();
      try {
        out.result = solveBinFlow(*jobs[k].law, jobs[k].settings);
      } catch (const std::exception& e) {
        out.error = e.what();
      }
      out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::lock_guard<std::mutex> lock(report);
      outcomes[k] = std::move(out);
      if (on_done) on_done(jobs[k], outcomes[k]);
    }
  };
  std::vector<std::thread> pool;
  const std::size_t extra = std::min<std::size_t>(static_cast<std::size_t>(threads), jobs.size());
  for (std::size_t t = 1; t < extra; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return outcomes;
}

}  // namespace continuum
