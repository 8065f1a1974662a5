#pragma once
// Progress of a run for the operator: a bar with elapsed time and ETA on a terminal, plain
// progress lines (every 10 %) otherwise, so logs and CI stay readable.
#include <chrono>
#include <cstdio>

namespace sistr::cli {

class ProgressDisplay {
  public:
    explicit ProgressDisplay(std::FILE* out);
    // Run time done and total (s); cheap to call every cycle (it redraws at most 10 times a
    // second).
    void Update(double done_s, double total_s);
    void Finish();

  private:
    using Clock = std::chrono::steady_clock;
    std::FILE* out_;
    bool terminal_;
    Clock::time_point start_ = Clock::now();
    Clock::time_point last_draw_{};
    int last_decile_ = -1;
    bool drawn_ = false;
};

}  // namespace sistr::cli
