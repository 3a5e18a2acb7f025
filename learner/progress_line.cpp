#include "learner/progress_line.h"

#include <unistd.h>

#include <cmath>

namespace swarmrl::learner {

std::string format_progress(const ProgressInfo& info) {
  char buf[320];
  char iter[32];
  if (info.iterations > 0) {
    std::snprintf(iter, sizeof iter, "%d/%d", info.iteration, info.iterations);
  } else {
    std::snprintf(iter, sizeof iter, "%d", info.iteration);
  }
  char reward[32];
  if (std::isnan(info.reward_mean)) {
    std::snprintf(reward, sizeof reward, "-");
  } else {
    std::snprintf(reward, sizeof reward, "%.1f", info.reward_mean);
  }
  char left[32];
  if (info.time_left_s < 0) {
    std::snprintf(left, sizeof left, "?");
  } else {
    const long s = std::lround(info.time_left_s);
    std::snprintf(left, sizeof left, "%ld:%02ld", s / 60, s % 60);
  }
  // The condition rule: how often bad and good UAVs fly crosswind ("-": no
  // episode of this iteration had both).
  const auto share = [](double v, char* out, std::size_t n) {
    if (std::isnan(v)) {
      std::snprintf(out, n, "-");
    } else {
      std::snprintf(out, n, "%.2f", v);
    }
  };
  char cross_bad[16], cross_good[16];
  share(info.cross_bad, cross_bad, sizeof cross_bad);
  share(info.cross_good, cross_good, sizeof cross_good);
  std::snprintf(buf, sizeof buf,
                "iter %s  steps %lld  %.0f steps/s  reward %s  coverage %.0f%%  crashes %.0f%%  "
                "cross bad %s good %s  kl %.4f  entropy %.3f  left %s",
                iter, info.timesteps, info.steps_per_s, reward, 100.0 * info.coverage_rate,
                100.0 * info.crash_rate, cross_bad, cross_good, info.kl, info.entropy, left);
  return buf;
}

ProgressLine::ProgressLine(std::FILE* out) : out_(out), tty_(::isatty(::fileno(out)) != 0) {}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::update(const ProgressInfo& info) {
  const std::string line = format_progress(info);
  if (tty_) {
    std::fprintf(out_, "\r\033[2K%s", line.c_str());
    open_line_ = true;
  } else {
    std::fprintf(out_, "%s\n", line.c_str());
  }
  std::fflush(out_);
}

void ProgressLine::finish() {
  if (open_line_) {
    std::fputc('\n', out_);
    std::fflush(out_);
    open_line_ = false;
  }
}

}  // namespace swarmrl::learner
