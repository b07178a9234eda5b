// The progress line of long runs on stderr: step, simulated time, particle-steps per
// second and the ETA. On a terminal one line is redrawn every few seconds; in a log
// (make -j, a batch job) a new line is printed every minute instead.
#pragma once
#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace io {

class Progress {
 public:
  Progress(long total_steps, std::size_t particles, bool enabled, double every_seconds = 5.0)
      : total_(total_steps), particles_(particles), enabled_(enabled), terminal_(isatty(2) != 0),
        every_(terminal_ ? every_seconds : 60.0), start_(std::chrono::steady_clock::now()), last_(start_) {}

  void update(long step, double time, double discharged_mass) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_).count() < every_ && step < total_) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? step / elapsed : 0.0;
    const double eta = rate > 0 ? (total_ - step) / rate : 0.0;
    std::fprintf(stderr, "%sstep %ld/%ld  t = %.2f  %.3g particle-steps/s  discharged %.1f  ETA %02d:%02d:%02d%s",
                 terminal_ ? "\r" : "", step, total_, time, rate * particles_, discharged_mass, static_cast<int>(eta) / 3600,
                 static_cast<int>(eta) / 60 % 60, static_cast<int>(eta) % 60, terminal_ ? " " : "\n");
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_ && terminal_) std::fprintf(stderr, "\n");
  }

 private:
  long total_;
  std::size_t particles_;
  bool enabled_;
  bool terminal_;
  double every_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace io
