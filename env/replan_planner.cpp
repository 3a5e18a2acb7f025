#include "env/replan_planner.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "env/region_partition.h"

namespace swarmrl::env {
namespace {

// Partition weights: an unvisited cell costs a step of its own and a place in
// a lane; a visited cell is at most crossed on the way, so it counts less.
constexpr int kUnvisitedWeight = 4;
constexpr int kVisitedWeight = 1;
// Refinement moves at most this many cells per free cell (it stops earlier
// once no single move shortens the longest walk).
constexpr int kRefineMovesPerCell = 1;

// Plans the walks of regions 0..k-1 (region r: active UAV uavs[r]).
class RegionWalks {
 public:
  RegionWalks(const SwarmView& view, const std::vector<int>& uavs)
      : view_(view),
        uavs_(uavs),
        in_region_(view.obstacle.size()),
        targets_(view.obstacle.size()) {}

  // The walk of region r; `patrol` says whether the region had no unvisited
  // cell (the walk then tours all of it).
  std::vector<int> walk(const std::vector<int>& region, int r, LaneAxis axis, bool* patrol) {
    bool any = false;
    for (std::size_t c = 0; c < region.size(); ++c) {
      in_region_[c] = region[c] == r;
      targets_[c] = in_region_[c] && !view_.visited[c];
      any = any || targets_[c];
    }
    if (patrol) *patrol = !any;
    const int start = view_.position[uavs_[r]];
    return plan_lanes(view_.width, view_.height, in_region_, any ? targets_ : in_region_, start,
                      axis);
  }

  // Steps to the region's last unvisited cell (0 if none).
  int length(const std::vector<int>& region, int r, LaneAxis axis) {
    bool patrol = false;
    const std::vector<int> w = walk(region, r, axis, &patrol);
    return patrol ? 0 : static_cast<int>(w.size()) - 1;
  }

 private:
  const SwarmView& view_;
  const std::vector<int>& uavs_;
  std::vector<bool> in_region_, targets_;
};

struct Score {
  int longest = 0, total = 0;
  bool operator<(const Score& o) const {
    return longest != o.longest ? longest < o.longest : total < o.total;
  }
};

Score score_of(const std::vector<int>& lengths) {
  Score s;
  for (int l : lengths) {
    s.longest = std::max(s.longest, l);
    s.total += l;
  }
  return s;
}

// Hill climbing on the walks: moves one boundary cell of the region with the
// longest walk to a neighbouring region, the move that lowers (longest walk,
// sum of walks) the most, while some move does.
void refine(const SwarmView& view, const std::vector<int>& seeds, const std::vector<LaneAxis>& axes,
            RegionWalks& walks, std::vector<int>& region) {
  const int k = static_cast<int>(seeds.size());
  if (k < 2) return;
  const int w = view.width, h = view.height, cells = w * h;
  std::vector<int> lengths(k);
  for (int r = 0; r < k; ++r) lengths[r] = walks.length(region, r, axes[r]);
  const int free = static_cast<int>(std::count(view.obstacle.begin(), view.obstacle.end(), 0));
  for (int move = 0; move < kRefineMovesPerCell * free; ++move) {
    const Score current = score_of(lengths);
    const int longest =
        static_cast<int>(std::max_element(lengths.begin(), lengths.end()) - lengths.begin());
    Score best = current;
    int best_cell = -1, best_to = -1, best_from_length = 0, best_to_length = 0;
    for (int c = 0; c < cells; ++c) {
      if (region[c] != longest || c == seeds[longest]) continue;
      const int x = c % w, y = c / w;
      const std::array<int, 4> next = {y + 1 < h ? c + w : -1, x + 1 < w ? c + 1 : -1,
                                       y > 0 ? c - w : -1, x > 0 ? c - 1 : -1};
      bool checked = false;
      std::array<int, 4> tried{-1, -1, -1, -1};
      for (int i = 0; i < 4; ++i) {
        const int n = next[i];
        if (n < 0 || region[n] < 0 || region[n] == longest) continue;
        const int to = region[n];
        if (std::find(tried.begin(), tried.end(), to) != tried.end()) continue;
        tried[i] = to;
        if (!checked) {
          if (!connected_without(w, h, region, longest, c, seeds[longest])) break;
          checked = true;
        }
        region[c] = to;
        std::vector<int> trial = lengths;
        trial[longest] = walks.length(region, longest, axes[longest]);
        trial[to] = walks.length(region, to, axes[to]);
        region[c] = longest;
        const Score s = score_of(trial);
        if (s < best) {
          best = s;
          best_cell = c;
          best_to = to;
          best_from_length = trial[longest];
          best_to_length = trial[to];
        }
      }
    }
    if (best_cell < 0) break;
    region[best_cell] = best_to;
    lengths[longest] = best_from_length;
    lengths[best_to] = best_to_length;
  }
}

}  // namespace

LaneAxis wind_axis(std::array<double, 2> wind) {
  return std::abs(wind[0]) >= std::abs(wind[1]) ? LaneAxis::AlongX : LaneAxis::AlongY;
}

LaneAxis cross_axis(std::array<double, 2> wind) {
  return wind_axis(wind) == LaneAxis::AlongX ? LaneAxis::AlongY : LaneAxis::AlongX;
}

int SwarmPlan::makespan() const {
  int longest = 0;
  for (std::size_t i = 0; i < walk.size(); ++i) {
    if (!patrol[i] && !walk[i].empty())
      longest = std::max(longest, static_cast<int>(walk[i].size()) - 1);
  }
  return longest;
}

SwarmPlan plan_swarm(const SwarmView& view) {
  const int n = view.num_uavs();
  const int cells = view.width * view.height;
  std::vector<int> uavs, seeds;
  std::vector<LaneAxis> axes;
  for (int i = 0; i < n; ++i) {
    if (!view.active[i]) continue;
    uavs.push_back(i);
    seeds.push_back(view.position[i]);
    axes.push_back(view.good[i] ? wind_axis(view.wind) : cross_axis(view.wind));
  }
  std::vector<int> weight(cells);
  for (int c = 0; c < cells; ++c) weight[c] = view.visited[c] ? kVisitedWeight : kUnvisitedWeight;

  SwarmPlan plan;
  plan.walk.assign(n, {});
  plan.axis.assign(n, LaneAxis::AlongX);
  plan.patrol.assign(n, 0);
  plan.region.assign(cells, -1);
  if (uavs.empty()) return plan;
  std::vector<int> region =
      partition_regions(view.width, view.height, view.obstacle, seeds, weight);
  RegionWalks walks(view, uavs);
  refine(view, seeds, axes, walks, region);

  for (int c = 0; c < cells; ++c) plan.region[c] = region[c] < 0 ? -1 : uavs[region[c]];
  for (std::size_t r = 0; r < uavs.size(); ++r) {
    const int i = uavs[r];
    bool patrol = false;
    plan.walk[i] = walks.walk(region, static_cast<int>(r), axes[r], &patrol);
    plan.axis[i] = axes[r];
    plan.patrol[i] = patrol;
  }
  return plan;
}

}  // namespace swarmrl::env
