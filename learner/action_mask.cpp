#include "learner/action_mask.h"

#include <cmath>
#include <cstdlib>

#include "env/coverage_env.h"

#include "idl/swarmrl.pb.h"

namespace swarmrl::learner {
namespace {

constexpr unsigned kAll = (1u << env::kNumActions) - 1;

}  // namespace

ActionMask ActionMask::from_config(const pb::ModelConfig& model, const env::ObsLayout& layout) {
  switch (model.action_mask()) {
    case pb::ModelConfig::BLOCKED_CELLS:
      return ActionMask(MaskMode::kBlockedCells, layout);
    case pb::ModelConfig::SHIELD:
      return ActionMask(MaskMode::kShield, layout);
    default:
      return ActionMask(MaskMode::kNone, layout);
  }
}

unsigned ActionMask::allowed(const float* obs) const {
  if (mode_ == MaskMode::kNone) return kAll;
  // Surroundings hold the map value of each neighbour: 1.0 for outside the
  // grid, an obstacle, another active UAV, or a cell at max_visits.
  const float* around = obs + layout_.surroundings();
  unsigned open = 0;
  for (int a = 0; a < env::kNumActions; ++a) {
    if (around[a] < 1.0f) open |= 1u << a;
  }
  if (open == 0) return kAll;
  if (mode_ == MaskMode::kBlockedCells) return open;

  // Positions in cells, decoded from the normalised own position and offsets.
  const int xd = layout_.x_divisor();
  const int yd = layout_.y_divisor();
  const int x = static_cast<int>(std::lround(obs[layout_.own_position()] * xd));
  const int y = static_cast<int>(std::lround(obs[layout_.own_position() + 1] * yd));
  unsigned safe = open;
  for (int j = 0; j < layout_.num_uavs - 1; ++j) {
    if (obs[layout_.other_active() + j] < 0.5f) continue;
    const int xj = x + static_cast<int>(std::lround(obs[layout_.other_offsets() + 2 * j] * xd));
    const int yj = y + static_cast<int>(std::lround(obs[layout_.other_offsets() + 2 * j + 1] * yd));
    for (int a = 0; a < env::kNumActions; ++a) {
      if (std::abs(x + env::kActionDx[a] - xj) + std::abs(y + env::kActionDy[a] - yj) == 1)
        safe &= ~(1u << a);
    }
  }
  return safe != 0 ? safe : open;
}

void ActionMask::apply(const float* obs, int n, float* logits) const {
  if (mode_ == MaskMode::kNone) return;
  const int d = layout_.size();
  for (int i = 0; i < n; ++i) {
    const unsigned ok = allowed(obs + static_cast<std::ptrdiff_t>(i) * d);
    float* column = logits + static_cast<std::ptrdiff_t>(i) * env::kNumActions;
    for (int a = 0; a < env::kNumActions; ++a) {
      if (!(ok & (1u << a))) column[a] = kMaskedLogit;
    }
  }
}

const char* mask_mode_name(MaskMode mode) {
  static constexpr const char* kNames[] = {"NO_MASK", "BLOCKED_CELLS", "SHIELD"};  // enum order
  return kNames[static_cast<int>(mode)];
}

}  // namespace swarmrl::learner
