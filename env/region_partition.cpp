#include "env/region_partition.h"

#include <algorithm>
#include <array>
#include <deque>

namespace swarmrl::env {
namespace {

struct Grid {
  int width, height;
  // Neighbours N, E, S, W (-1 outside).
  std::array<int, 4> neighbours(int c) const {
    const int x = c % width, y = c / width;
    return {y + 1 < height ? c + width : -1, x + 1 < width ? c + 1 : -1, y > 0 ? c - width : -1,
            x > 0 ? c - 1 : -1};
  }
};

}  // namespace

bool connected_without(int width, int height, const std::vector<int>& region, int r, int removed,
                       int start) {
  const Grid g{width, height};
  std::vector<std::uint8_t> seen(region.size(), 0);
  std::vector<int> stack = {start};
  seen[start] = 1;
  seen[removed] = 1;
  int reached = 1;
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    for (int n : g.neighbours(c)) {
      if (n >= 0 && !seen[n] && region[n] == r) {
        seen[n] = 1;
        ++reached;
        stack.push_back(n);
      }
    }
  }
  const int size = static_cast<int>(std::count(region.begin(), region.end(), r));
  return reached == size - 1;
}

std::vector<int> partition_regions(int width, int height, const std::vector<std::uint8_t>& obstacle,
                                   const std::vector<int>& starts) {
  return partition_regions(width, height, obstacle, starts,
                           std::vector<int>(static_cast<std::size_t>(width) * height, 1));
}

std::vector<int> partition_regions(int width, int height, const std::vector<std::uint8_t>& obstacle,
                                   const std::vector<int>& starts, const std::vector<int>& weight) {
  const Grid g{width, height};
  const int cells = width * height;
  const int k = static_cast<int>(starts.size());
  std::vector<int> region(cells, -1);
  std::vector<long> load(k, 0);
  std::vector<std::deque<int>> frontier(k);
  std::vector<bool> stuck(k, false);
  int unassigned = 0;
  for (int c = 0; c < cells; ++c) unassigned += !obstacle[c];
  for (int r = 0; r < k; ++r) {
    region[starts[r]] = r;
    load[r] = weight[starts[r]];
    frontier[r].push_back(starts[r]);
    --unassigned;
  }

  // Balanced growth: the lightest region that can grow takes the unassigned
  // neighbour nearest (in breadth-first order) to its start.
  while (unassigned > 0) {
    int pick = -1;
    for (int r = 0; r < k; ++r) {
      if (!stuck[r] && (pick < 0 || load[r] < load[pick])) pick = r;
    }
    if (pick < 0) break;  // free space not connected: leave the rest unassigned
    bool grown = false;
    while (!frontier[pick].empty() && !grown) {
      const int c = frontier[pick].front();
      for (int n : g.neighbours(c)) {
        if (n >= 0 && !obstacle[n] && region[n] < 0) {
          region[n] = pick;
          frontier[pick].push_back(n);
          load[pick] += weight[n];
          --unassigned;
          grown = true;
          break;
        }
      }
      if (!grown) frontier[pick].pop_front();
    }
    if (!grown) stuck[pick] = true;
  }

  // Balancing: move a boundary cell from a heavier region to a lighter
  // neighbour (never a start cell, never disconnecting the donor).
  for (int round = 0; round < 4 * cells; ++round) {
    bool moved = false;
    for (int c = 0; c < cells && !moved; ++c) {
      const int d = region[c];
      if (d < 0 || c == starts[d] || weight[c] <= 0) continue;
      for (int n : g.neighbours(c)) {
        if (n < 0) continue;
        const int r = region[n];
        if (r < 0 || r == d || load[d] - weight[c] < load[r] + weight[c]) continue;
        if (!connected_without(width, height, region, d, c, starts[d])) break;
        region[c] = r;
        load[d] -= weight[c];
        load[r] += weight[c];
        moved = true;
        break;
      }
    }
    if (!moved) break;
  }
  return region;
}

}  // namespace swarmrl::env
