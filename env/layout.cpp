#include "env/layout.h"

#include <algorithm>

namespace swarmrl::env {

LayoutSampler::LayoutSampler(int width, int height, int num_uavs, int num_obstacles)
    : width_(width),
      height_(height),
      num_uavs_(num_uavs),
      num_obstacles_(num_obstacles),
      obstacle_(static_cast<std::size_t>(width) * height),
      queue_(obstacle_.size()),
      seen_(obstacle_.size()),
      taken_(obstacle_.size()),
      start_(static_cast<std::size_t>(std::max(num_uavs, 0))),
      side_(start_.size()) {
  candidates_.reserve(static_cast<std::size_t>(std::max(width, height)));
  placed_.reserve(static_cast<std::size_t>(std::max(num_obstacles, 0)));
}

bool LayoutSampler::draw(Rng& rng, int max_attempts) {
  for (int attempt = 0; attempt < max_attempts; ++attempt) {
    if (draw_obstacles(rng) && draw_starts(rng)) return true;
  }
  return false;
}

// Rule 1: num_obstacles distinct cells (a uniform subset, by rejection of
// repeats); the free cells must be one 4-connected region.
bool LayoutSampler::draw_obstacles(Rng& rng) {
  std::fill(obstacle_.begin(), obstacle_.end(), 0);
  placed_.clear();
  const auto cells = static_cast<std::uint64_t>(obstacle_.size());
  while (static_cast<int>(placed_.size()) < num_obstacles_) {
    const auto c = static_cast<int>(rng.uniform_int(cells));
    if (!obstacle_[c]) {
      obstacle_[c] = 1;
      placed_.push_back(c);
    }
  }
  return obstacles_isolated() || free_space_connected();
}

// Shortcut for sparse obstacles: on a grid at least 2 wide and high, an
// obstacle whose 8 neighbours are all free (or outside) cannot disconnect the
// free space (its free 4-neighbours connect around it through the diagonal
// cells). So if no two obstacles touch, even diagonally, it is connected.
bool LayoutSampler::obstacles_isolated() const {
  if (width_ < 2 || height_ < 2 || num_obstacles_ > kMaxIsolatedCheck) return false;
  for (std::size_t i = 0; i < placed_.size(); ++i) {
    for (std::size_t j = i + 1; j < placed_.size(); ++j) {
      const int dx = placed_[i] % width_ - placed_[j] % width_;
      const int dy = placed_[i] / width_ - placed_[j] / width_;
      if (dx >= -1 && dx <= 1 && dy >= -1 && dy <= 1) return false;
    }
  }
  return true;
}

bool LayoutSampler::free_space_connected() {
  const int cells = width_ * height_;
  const int free_cells = cells - num_obstacles_;
  if (free_cells <= 0) return false;
  std::fill(seen_.begin(), seen_.end(), 0);
  int first = 0;
  while (obstacle_[first]) ++first;
  int head = 0, tail = 0;
  queue_[tail++] = first;
  seen_[first] = 1;
  while (head < tail) {
    const int c = queue_[head++];
    const int x = c % width_, y = c / width_;
    const int neighbours[4] = {y + 1 < height_ ? c + width_ : -1, x + 1 < width_ ? c + 1 : -1,
                               y > 0 ? c - width_ : -1, x > 0 ? c - 1 : -1};
    for (int n : neighbours) {
      if (n >= 0 && !obstacle_[n] && !seen_[n]) {
        seen_[n] = 1;
        queue_[tail++] = n;
      }
    }
  }
  return tail == free_cells;
}

// Rule 2: a random order of the sides N, E, S, W (UAV k gets side
// order[k mod 4], so up to 4 UAVs draw exactly as when each had a side of its
// own); each start cell uniform among its side's free cells not taken by an
// earlier UAV (the same distribution as redrawing an obstacle or taken cell).
bool LayoutSampler::draw_starts(Rng& rng) {
  std::array<int, kSides> sides = {kSideN, kSideE, kSideS, kSideW};
  for (int i = kSides - 1; i > 0; --i) {
    const auto j = static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(i) + 1));
    std::swap(sides[i], sides[j]);
  }
  bool drawn = true;
  int u = 0;
  for (; u < num_uavs_; ++u) {
    const int side = sides[u % kSides];
    side_[u] = side;
    candidates_.clear();
    const int length = (side == kSideN || side == kSideS) ? width_ : height_;
    for (int k = 0; k < length; ++k) {
      int c = 0;
      switch (side) {
        case kSideN:
          c = (height_ - 1) * width_ + k;
          break;
        case kSideE:
          c = k * width_ + (width_ - 1);
          break;
        case kSideS:
          c = k;
          break;
        default:
          c = k * width_;
          break;
      }
      if (obstacle_[c] || taken_[c]) continue;
      candidates_.push_back(c);
    }
    if (candidates_.empty()) {
      drawn = false;
      break;
    }
    start_[u] = candidates_[rng.uniform_int(candidates_.size())];
    taken_[start_[u]] = 1;
  }
  for (int v = 0; v < u; ++v) taken_[start_[v]] = 0;  // clean for the next attempt
  return drawn;
}

}  // namespace swarmrl::env
