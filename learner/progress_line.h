// The per-iteration progress line of `swarmrl train`: redrawn in place on a
// terminal, one plain line per iteration when the output is piped.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace swarmrl::learner {

struct ProgressInfo {
  int iteration = 0;
  int iterations = 0;  // 0: no limit
  long long timesteps = 0;
  double steps_per_s = 0.0;
  double reward_mean = 0.0;          // NaN: no episode ended yet
  double coverage_rate = 0.0;        // share of ended episodes that were COMPLETE
  double crash_rate = 0.0;           // share of ended episodes in which a UAV crashed
  double cross_bad = std::nan("");   // CROSS share of bad / good UAVs' moves this
  double cross_good = std::nan("");  // iteration; NaN: no such move
  double kl = 0.0;
  double entropy = 0.0;
  double time_left_s = -1.0;  // < 0: unknown
};

std::string format_progress(const ProgressInfo& info);

class ProgressLine {
 public:
  // `tty`: whether `out` is a terminal (isatty of its fd by default).
  explicit ProgressLine(std::FILE* out);
  ProgressLine(std::FILE* out, bool tty) : out_(out), tty_(tty) {}
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void update(const ProgressInfo& info);
  // Ends a redrawn line so later output starts on a fresh line.
  void finish();
  bool tty() const { return tty_; }

 private:
  std::FILE* out_;
  bool tty_;
  bool open_line_ = false;
};

}  // namespace swarmrl::learner
