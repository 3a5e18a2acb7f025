#include "env/lane_planner.h"

#include <algorithm>
#include <array>

namespace swarmrl::env {
namespace {

// Shortest path from `from` to `to` inside the region (neighbours tried N, E,
// S, W for determinism); appends it without `from` to `walk`.
void append_path(int width, int height, const std::vector<bool>& in_region, int from, int to,
                 std::vector<int>& walk, std::vector<int>& parent, std::vector<int>& queue) {
  std::fill(parent.begin(), parent.end(), -1);
  parent[from] = from;
  queue.clear();
  queue.push_back(from);
  for (std::size_t head = 0; head < queue.size() && parent[to] < 0; ++head) {
    const int c = queue[head];
    const int x = c % width, y = c / width;
    const std::array<int, 4> next = {y + 1 < height ? c + width : -1, x + 1 < width ? c + 1 : -1,
                                     y > 0 ? c - width : -1, x > 0 ? c - 1 : -1};
    for (int n : next) {
      if (n >= 0 && in_region[n] && parent[n] < 0) {
        parent[n] = c;
        queue.push_back(n);
      }
    }
  }
  if (parent[to] < 0) return;  // unreachable (region not connected): skip
  const std::size_t mark = walk.size();
  for (int c = to; c != from; c = parent[c]) walk.push_back(c);
  std::reverse(walk.begin() + static_cast<std::ptrdiff_t>(mark), walk.end());
}

std::vector<int> walk_in_order(int width, int height, const std::vector<bool>& in_region, int start,
                               const std::vector<int>& order) {
  std::vector<int> walk = {start};
  std::vector<bool> visited(in_region.size(), false);
  std::vector<int> parent(in_region.size()), queue;
  visited[start] = true;
  int current = start;
  for (int target : order) {
    if (visited[target]) continue;
    const std::size_t mark = walk.size();
    append_path(width, height, in_region, current, target, walk, parent, queue);
    if (walk.size() == mark) continue;
    for (std::size_t k = mark; k < walk.size(); ++k) visited[walk[k]] = true;
    current = target;
  }
  return walk;
}

}  // namespace

std::vector<int> plan_lanes(int width, int height, const std::vector<bool>& in_region, int start,
                            LaneAxis axis) {
  return plan_lanes(width, height, in_region, in_region, start, axis);
}

std::vector<int> plan_lanes(int width, int height, const std::vector<bool>& in_region,
                            const std::vector<bool>& targets, int start, LaneAxis axis) {
  // Lane l, position p -> cell; lanes are rows (AlongX) or columns (AlongY).
  const int lanes = axis == LaneAxis::AlongX ? height : width;
  const int length = axis == LaneAxis::AlongX ? width : height;
  const auto cell = [&](int l, int p) {
    return axis == LaneAxis::AlongX ? l * width + p : p * width + l;
  };
  std::vector<int> best;
  for (int variant = 0; variant < 4; ++variant) {
    const bool lanes_reversed = variant & 1;
    const bool first_reversed = variant & 2;
    std::vector<int> order;
    int lane_number = 0;
    for (int i = 0; i < lanes; ++i) {
      const int l = lanes_reversed ? lanes - 1 - i : i;
      bool any = false;
      for (int p = 0; p < length; ++p) any = any || targets[cell(l, p)];
      if (!any) continue;
      const bool reversed = (lane_number % 2 == 1) != first_reversed;
      for (int j = 0; j < length; ++j) {
        const int p = reversed ? length - 1 - j : j;
        if (targets[cell(l, p)]) order.push_back(cell(l, p));
      }
      ++lane_number;
    }
    std::vector<int> walk = walk_in_order(width, height, in_region, start, order);
    if (best.empty() || walk.size() < best.size()) best = std::move(walk);
  }
  return best;
}

}  // namespace swarmrl::env
