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

// Is region r (all of it) 4-connected, reached from `start`?
// Cells of region r reached from `start` over 4-neighbours, never entering a
// cell `seen` marks already (the caller's cleared or pre-marked table).
int flood(const Grid& g, const std::vector<int>& region, int r, int start,
          std::vector<std::uint8_t>& seen, std::vector<int>& stack) {
  stack.assign(1, start);
  seen[start] = 1;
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
  return reached;
}

bool connected(const Grid& g, const std::vector<int>& region, int r, int start,
               std::vector<std::uint8_t>& seen, std::vector<int>& stack) {
  std::fill(seen.begin(), seen.end(), 0);
  return flood(g, region, r, start, seen, stack) ==
         static_cast<int>(std::count(region.begin(), region.end(), r));
}

long squared_loads(const std::vector<long>& load) {
  long sum = 0;
  for (long l : load) sum += l * l;
  return sum;
}

// Chain balancing, after the direct moves: a light region whose heavier
// neighbours cannot give it a cell without falling apart (thin regions, as
// many start cells close together grow) takes one from a neighbour that can
// give one, which takes one from its neighbour, and so on to a region heavier
// by at least two cells' weight: a chain r <- d1 <- ... <- dm moves one cell
// per link, so r gains, dm loses and the regions between keep about their
// load. A chain is kept only if every region stays connected and the sum of
// squared loads drops. With two regions every chain is a direct move, which
// the first pass has already made: it changes nothing there.
void chain_balance(const Grid& g, const std::vector<std::uint8_t>& obstacle,
                   const std::vector<int>& starts, const std::vector<int>& weight,
                   std::vector<int>& region, std::vector<long>& load) {
  const int k = static_cast<int>(starts.size());
  const int cells = g.width * g.height;
  if (k < 3) return;
  std::vector<int> parent(k), give(k), queue, order(k), moved_cell, moved_from;
  std::vector<std::uint8_t> reached(k), seen(cells);
  std::vector<int> stack;
  for (int round = 0; round < cells; ++round) {
    for (int r = 0; r < k; ++r) order[r] = r;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return load[a] < load[b]; });
    bool applied = false;
    for (int oi = 0; oi < k && !applied; ++oi) {
      const int r = order[oi];
      std::fill(reached.begin(), reached.end(), 0);
      reached[r] = 1;
      queue.assign(1, r);
      int found = -1;
      for (std::size_t head = 0; head < queue.size() && found < 0; ++head) {
        const int q = queue[head];
        for (int c = 0; c < cells && found < 0; ++c) {
          if (region[c] != q) continue;
          for (int n : g.neighbours(c)) {
            if (n < 0 || obstacle[n]) continue;
            const int d = region[n];
            if (d < 0 || reached[d] || n == starts[d] || weight[n] <= 0) continue;
            if (!connected_without(g.width, g.height, region, d, n, starts[d])) continue;
            reached[d] = 1;
            parent[d] = q;
            give[d] = n;
            queue.push_back(d);
            if (load[d] >= load[r] + 2L * weight[n]) {
              found = d;
              break;
            }
          }
        }
      }
      if (found < 0) continue;
      // Apply the chain from r outwards; undo it unless it helps.
      const long before = squared_loads(load);
      moved_cell.clear();
      moved_from.clear();
      for (int d = found; d != r; d = parent[d]) {
        moved_cell.push_back(give[d]);
        moved_from.push_back(d);
        region[give[d]] = parent[d];
        load[d] -= weight[give[d]];
        load[parent[d]] += weight[give[d]];
      }
      bool ok = squared_loads(load) < before;
      for (std::size_t m = 0; m < moved_from.size() && ok; ++m) {
        ok =
            connected(g, region, moved_from[m], starts[moved_from[m]], seen, stack) &&
            connected(g, region, region[moved_cell[m]], starts[region[moved_cell[m]]], seen, stack);
      }
      if (ok) {
        applied = true;
        continue;
      }
      for (std::size_t m = moved_cell.size(); m-- > 0;) {
        const int c = moved_cell[m];
        load[region[c]] -= weight[c];
        load[moved_from[m]] += weight[c];
        region[c] = moved_from[m];
      }
    }
    if (!applied) break;
  }
}

}  // namespace

bool connected_without(int width, int height, const std::vector<int>& region, int r, int removed,
                       int start) {
  const Grid g{width, height};
  std::vector<std::uint8_t> seen(region.size(), 0);
  std::vector<int> stack;
  seen[removed] = 1;
  const int size = static_cast<int>(std::count(region.begin(), region.end(), r));
  return flood(g, region, r, start, seen, stack) == size - 1;
}

std::vector<int> partition_regions(int width, int height, const std::vector<std::uint8_t>& obstacle,
                                   const std::vector<int>& starts) {
  return partition_regions(width, height, obstacle, starts,
                           std::vector<int>(static_cast<std::size_t>(width) * height, 1));
}

namespace {

// Balanced growth: the lightest region that can grow takes the unassigned
// neighbour nearest (in breadth-first order) to its start. Ties go to the
// lower region, or with `constrained_first` to the region with the fewest
// unassigned cells next to it (the one most at risk of being walled in, as a
// UAV in a corner between other starts is).
void grow_greedy(const Grid& g, const std::vector<std::uint8_t>& obstacle,
                 const std::vector<int>& starts, const std::vector<int>& weight,
                 std::vector<int>& region, std::vector<long>& load, bool constrained_first) {
  const int cells = g.width * g.height;
  const int k = static_cast<int>(starts.size());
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
  std::vector<int> mark(cells, -1);
  // Unassigned cells next to region r (its frontier's neighbours), counted once.
  const auto options = [&](int r) {
    int count = 0;
    for (int c : frontier[r]) {
      for (int n : g.neighbours(c)) {
        if (n >= 0 && !obstacle[n] && region[n] < 0 && mark[n] != r) {
          mark[n] = r;
          ++count;
        }
      }
    }
    for (int c : frontier[r]) {  // unmark for the next count
      for (int n : g.neighbours(c)) {
        if (n >= 0 && mark[n] == r) mark[n] = -1;
      }
    }
    return count;
  };
  while (unassigned > 0) {
    int pick = -1, pick_options = 0;
    for (int r = 0; r < k; ++r) {
      if (stuck[r]) continue;
      if (pick < 0 || load[r] < load[pick]) {
        pick = r;
        pick_options = constrained_first ? options(r) : 0;
      } else if (constrained_first && load[r] == load[pick]) {
        const int o = options(r);
        if (o < pick_options) pick = r, pick_options = o;
      }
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
}

// Nearest start: each free cell goes to the start nearest by breadth-first
// distance (ties to the lower region), one simultaneous breadth-first search
// from all starts. Every region is connected (a cell's predecessor on its
// shortest path belongs to the same region) and compact, so the moves of
// balance_direct are rarely blocked, as they can be after grow_greedy when
// many starts lie close together.
void grow_nearest(const Grid& g, const std::vector<std::uint8_t>& obstacle,
                  const std::vector<int>& starts, const std::vector<int>& weight,
                  std::vector<int>& region, std::vector<long>& load) {
  const int k = static_cast<int>(starts.size());
  std::deque<int> queue;
  for (int r = 0; r < k; ++r) {
    region[starts[r]] = r;
    load[r] = weight[starts[r]];
    queue.push_back(starts[r]);
  }
  while (!queue.empty()) {  // FIFO from the starts in region order: ties to the lower region
    const int c = queue.front();
    queue.pop_front();
    for (int n : g.neighbours(c)) {
      if (n < 0 || obstacle[n] || region[n] >= 0) continue;
      region[n] = region[c];
      load[region[c]] += weight[n];
      queue.push_back(n);
    }
  }
}

// Balancing: move a boundary cell from a heavier region to a lighter
// neighbour (never a start cell, never disconnecting the donor).
void balance_direct(const Grid& g, const std::vector<int>& starts, const std::vector<int>& weight,
                    std::vector<int>& region, std::vector<long>& load) {
  const int cells = g.width * g.height;
  for (int round = 0; round < 4 * cells; ++round) {
    bool moved = false;
    for (int c = 0; c < cells && !moved; ++c) {
      const int d = region[c];
      if (d < 0 || c == starts[d] || weight[c] <= 0) continue;
      for (int n : g.neighbours(c)) {
        if (n < 0) continue;
        const int r = region[n];
        if (r < 0 || r == d || load[d] - weight[c] < load[r] + weight[c]) continue;
        if (!connected_without(g.width, g.height, region, d, c, starts[d])) break;
        region[c] = r;
        load[d] -= weight[c];
        load[r] += weight[c];
        moved = true;
        break;
      }
    }
    if (!moved) break;
  }
}

// (sum of squared loads, heaviest region): lower is more balanced (the total
// is the same for every partition of the same cells).
std::pair<long, long> imbalance(const std::vector<long>& load) {
  return {squared_loads(load), load.empty() ? 0 : *std::max_element(load.begin(), load.end())};
}

}  // namespace

std::vector<int> partition_regions(int width, int height, const std::vector<std::uint8_t>& obstacle,
                                   const std::vector<int>& starts, const std::vector<int>& weight) {
  const Grid g{width, height};
  const int cells = width * height;
  const int k = static_cast<int>(starts.size());
  std::vector<int> region(cells, -1);
  std::vector<long> load(k, 0);
  grow_greedy(g, obstacle, starts, weight, region, load, /*constrained_first=*/false);
  balance_direct(g, starts, weight, region, load);
  chain_balance(g, obstacle, starts, weight, region, load);
  // Still unbalanced by more than a move would fix (regions walled in or
  // left thin by greedy growth from start cells close together, as large
  // swarms have): try growth that lets the most constrained region grow
  // first, and the nearest-start partition, balanced the same way, and keep
  // the most balanced. Balanced results stay as they were.
  const int heaviest_cell = *std::max_element(weight.begin(), weight.end());
  const auto spread = [&] {
    return *std::max_element(load.begin(), load.end()) -
           *std::min_element(load.begin(), load.end());
  };
  if (k >= 2 && spread() > 2L * heaviest_cell) {
    for (const bool nearest : {false, true}) {
      std::vector<int> other(cells, -1);
      std::vector<long> other_load(k, 0);
      if (nearest) {
        grow_nearest(g, obstacle, starts, weight, other, other_load);
      } else {
        grow_greedy(g, obstacle, starts, weight, other, other_load, /*constrained_first=*/true);
      }
      balance_direct(g, starts, weight, other, other_load);
      chain_balance(g, obstacle, starts, weight, other, other_load);
      if (imbalance(other_load) < imbalance(load)) {
        region.swap(other);
        load.swap(other_load);
      }
    }
  }
  return region;
}

}  // namespace swarmrl::env
