// The force pass's near-pair cache: the listed pairs whose gap was below the near skin
// when their chunk last refreshed them, which the force pass tests alone until the
// spheres may have closed that gap (src/dem/README.md). A speed setting only: no result
// depends on the near skin.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace dem {

// Owners per block of the force pass; the near pairs are kept per block.
constexpr std::size_t kOwnerBlock = 128;

class NearPairs {
 public:
  explicit NearPairs(double near_skin = 0.0) : near_skin_(near_skin) {}

  // After a list build: room for its pairs, and every chunk refreshes in its next pass.
  void reset(std::size_t pairs, std::size_t particles, std::size_t chunks) {
    first_.resize(pairs);
    second_.resize(pairs);
    gamma_.resize(pairs);
    end_.resize(particles);
    chunks_.assign(chunks, ChunkState{});
  }

  // Chunk c's pass begins, its state kept for undo(); in a step's pass, `travel` is how
  // far its pairs' gaps may have closed in the step. True: the pass refreshes the chunk.
  bool beginPass(std::size_t c, std::optional<double> travel) {
    ChunkState& s = chunks_[c];
    s.travel_before = s.travel;
    s.refresh_before = s.refresh;
    s.refreshed = 0;
    if (travel) {
      s.travel += *travel;
      if (2.0 * s.travel + 1e-9 >= near_skin_) s.refresh = 1;
    }
    return s.refresh != 0;
  }
  // The pass that began refreshed the chunk: its travel counts from 0 again.
  void refreshed(std::size_t c) {
    ChunkState& s = chunks_[c];
    s.refresh = 0;
    s.travel = 0.0;
    s.refreshed = 1;
  }
  // Chunk c as before its last pass, run ahead of a gate that closed; true if that pass
  // refreshed. Its new near pairs are kept: taken later than the ones they replace, they
  // hold every pair that touches for at least as long.
  bool undo(std::size_t c) {
    ChunkState& s = chunks_[c];
    s.travel = s.travel_before;
    s.refresh = s.refresh_before;
    return s.refreshed != 0;
  }
  // No chunk waits for a refresh: the near pairs hold every pair that touches now.
  bool hold() const {
    return std::none_of(chunks_.begin(), chunks_.end(), [](const ChunkState& s) { return s.refresh != 0; });
  }

  // Pair h joins first()[h] and second()[h], of damping gamma()[h]; the block of owners
  // from i0 keeps its pairs in place from its first list slot b, in [b, blockEnd(i0)).
  std::int32_t* first() { return first_.data(); }
  std::int32_t* second() { return second_.data(); }
  double* gamma() { return gamma_.data(); }
  const std::int32_t* first() const { return first_.data(); }
  const std::int32_t* second() const { return second_.data(); }
  const double* gamma() const { return gamma_.data(); }
  std::uint32_t* blockEnds() { return end_.data(); }
  std::uint32_t blockEnd(std::size_t i0) const { return end_[i0]; }

  // Refreshes in passes: a pass that refreshes every chunk counts 1.
  void countRefreshes(long chunks_refreshed) {
    refreshes_ += static_cast<double>(chunks_refreshed) / static_cast<double>(chunks_.size());
  }
  double refreshes() const { return refreshes_; }

 private:
  // Per chunk: refresh in the next pass; the travel since the last refresh; both as they
  // were before the last pass, and whether it refreshed. Written by the chunk's task: a
  // cache line of its own, no false sharing between threads.
  struct alignas(64) ChunkState {
    double travel = 0.0;
    std::uint8_t refresh = 1;
    double travel_before = 0.0;
    std::uint8_t refresh_before = 1;
    std::uint8_t refreshed = 0;
  };
  double near_skin_;
  std::vector<std::int32_t> first_, second_;
  std::vector<double> gamma_;
  std::vector<std::uint32_t> end_;
  std::vector<ChunkState> chunks_;
  double refreshes_ = 0.0;
};

}  // namespace dem
