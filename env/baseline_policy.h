// The pre-divided baseline, the paper's point of comparison: the free cells
// are split into one contiguous region per UAV (region_partition.h) and each
// UAV covers its own region in boustrophedon lanes (lane_planner.h). Paths
// never leave the own region, so UAVs never collide; a UAV that is done flies
// its walk back and forth (every UAV must move every step) until that would
// enter a cell visited max_visits times (the mission would end INEFFICIENT);
// from then on it patrols its region's least visited cells. A UAV whose
// region is its start cell alone has no walk to fly: it leaves it for its
// least visited neighbour that no other UAV enters, and so on (fallback()).
//   Fixed: lanes east-west for every UAV (blind to condition and wind).
//   Wind:  good UAVs fly lanes along the wind axis (head/tail legs), bad UAVs
//          lanes across it (crosswind legs).
#pragma once

#include <cstdint>
#include <vector>

#include "env/lane_planner.h"
#include "env/policy.h"

namespace swarmrl::env {

class BaselinePolicy final : public Policy {
 public:
  enum class Variant { Fixed, Wind };
  explicit BaselinePolicy(Variant variant) : variant_(variant) {}

  void begin_episode(const CoverageEnv& env) override;
  void act(const CoverageEnv& env, const float* obs, std::int32_t* actions) override;

  // The plan of the current episode.
  const std::vector<int>& regions() const { return regions_; }
  const std::vector<int>& walk(int uav) const { return walks_[uav]; }
  LaneAxis axis(int uav) const { return axes_[uav]; }

 private:
  int planned_cell(int uav, int t) const;
  bool safe(const CoverageEnv& env, int uav, int action) const;
  int fallback(const CoverageEnv& env, int uav, int planned) const;
  int patrol(const CoverageEnv& env, int uav) const;

  Variant variant_;
  std::vector<int> regions_;
  std::vector<std::vector<int>> walks_;
  std::vector<LaneAxis> axes_;
  // act()'s per-UAV scratch, sized by begin_episode(): the cell each UAV
  // will enter (chosen, or planned for those not yet chosen).
  std::vector<int> targets_;
  std::vector<std::uint8_t> patrol_;  // per UAV: patrolling its region (patrol())
  int t_ = 0;
};

}  // namespace swarmrl::env
