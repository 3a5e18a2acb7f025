#include "region_partition.h"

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

// Is region `r` without cell `removed` still 4-connected?
bool connected_without(const Grid& g, const std::vector<int>& region, int r, int removed, int start) {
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

}  // namespace

std::vector<int> partition_regions(int width, int height, const std::vector<std::uint8_t>& obstacle,
                                   const std::vector<int>& starts) {
  const Grid g{width, height};
  const int cells = width * height;
  const int k = static_cast<int>(starts.size());
  std::vector<int> region(cells, -1);
  std::vector<int> size(k, 1);
  std::vector<std::deque<int>> frontier(k);
  std::vector<bool> stuck(k, false);
  int unassigned = 0;
  for (int c = 0; c < cells; ++c) unassigned += !obstacle[c];
  for (int r = 0; r < k; ++r) {
    region[starts[r]] = r;
    frontier[r].push_back(starts[r]);
    --unassigned;
  }

  // Balanced growth: the smallest region that can grow takes the unassigned
  // neighbour nearest (in breadth-first order) to its start.
  while (unassigned > 0) {
    int pick = -1;
    for (int r = 0; r < k; ++r) {
      if (!stuck[r] && (pick < 0 || size[r] < size[pick])) pick = r;
    }
    if (pick < 0) break;  // free space not connected: leave the rest unassigned
    bool grown = false;
    while (!frontier[pick].empty() && !grown) {
      const int c = frontier[pick].front();
      for (int n : g.neighbours(c)) {
        if (n >= 0 && !obstacle[n] && region[n] < 0) {
          region[n] = pick;
          frontier[pick].push_back(n);
          ++size[pick];
          --unassigned;
          grown = true;
          break;
        }
      }
      if (!grown) frontier[pick].pop_front();
    }
    if (!grown) stuck[pick] = true;
  }

  // Balancing: move a boundary cell from a larger region to a smaller
  // neighbour (never a start cell, never disconnecting the donor).
  for (int round = 0; round < 4 * cells; ++round) {
    bool moved = false;
    for (int c = 0; c < cells && !moved; ++c) {
      const int d = region[c];
      if (d < 0 || c == starts[d]) continue;
      for (int n : g.neighbours(c)) {
        if (n < 0) continue;
        const int r = region[n];
        if (r < 0 || r == d || size[d] <= size[r] + 1) continue;
        if (!connected_without(g, region, d, c, starts[d])) break;
        region[c] = r;
        --size[d];
        ++size[r];
        moved = true;
        break;
      }
    }
    if (!moved) break;
  }
  return region;
}

}  // namespace swarmrl::env
