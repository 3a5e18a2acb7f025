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

// The map value of the neighbour in direction a: PAPER's surroundings, or
// the 4 cells next to the centre of LOCAL's view (the same values).
float ActionMask::neighbour_value(const float* obs, int a) const {
  if (layout_.kind() == env::ObservationKind::Local) {
    return obs[layout_.local_view() + layout_.view_index(env::kActionDx[a], env::kActionDy[a])];
  }
  return obs[layout_.surroundings() + a];
}

// Moves into a cell next to the other active UAV at offset (dx, dy) in cells.
unsigned ActionMask::next_to(int dx, int dy) {
  unsigned unsafe = 0;
  for (int a = 0; a < env::kNumActions; ++a) {
    if (std::abs(env::kActionDx[a] - dx) + std::abs(env::kActionDy[a] - dy) == 1) unsafe |= 1u << a;
  }
  return unsafe;
}

// PAPER: every other active UAV's offset is in the observation.
unsigned ActionMask::unsafe_paper(const float* obs) const {
  const int xd = layout_.x_divisor();
  const int yd = layout_.y_divisor();
  unsigned unsafe = 0;
  for (int j = 0; j < layout_.num_uavs() - 1; ++j) {
    if (obs[layout_.other_active() + j] < 0.5f) continue;
    const int dx = static_cast<int>(std::lround(obs[layout_.other_offsets() + 2 * j] * xd));
    const int dy = static_cast<int>(std::lround(obs[layout_.other_offsets() + 2 * j + 1] * yd));
    unsafe |= next_to(dx, dy);
  }
  return unsafe;
}

// LOCAL: a move's target is next to another UAV only if that UAV is at
// Manhattan distance 2 (at distance 1 it is not next to any target). The
// nearest-neighbour slots are sorted by distance, so they hold every UAV
// within distance 2 unless all k slots are that near (or k is 0): then more
// may be unseen, and every distance-2 cell the view shows as 1.0 (a UAV, but
// also an obstacle, a full cell or outside the grid) or does not show
// (view_radius 1) counts as holding one. That errs on the safe side: it may
// mask a move the PAPER mask would allow, never the reverse.
unsigned ActionMask::unsafe_local(const float* obs) const {
  const int xd = layout_.x_divisor();
  const int yd = layout_.y_divisor();
  const int k = layout_.dims().neighbours;
  const float* slot = obs + layout_.neighbours();
  unsigned unsafe = 0;
  bool complete = false;  // every UAV within distance 2 is in a slot
  for (int n = 0; n < k && !complete; ++n, slot += 4) {
    if (slot[3] < 0.5f) {  // an empty slot: no more UAVs
      complete = true;
      break;
    }
    const int dx = static_cast<int>(std::lround(slot[0] * xd));
    const int dy = static_cast<int>(std::lround(slot[1] * yd));
    if (std::abs(dx) + std::abs(dy) > 2) {
      complete = true;  // sorted: none of the later ones is nearer
      break;
    }
    unsafe |= next_to(dx, dy);
  }
  if (complete) return unsafe;
  const int r = layout_.dims().view_radius;
  for (int dx = -2; dx <= 2; ++dx) {
    for (int dy = -2; dy <= 2; ++dy) {
      if (std::abs(dx) + std::abs(dy) != 2) continue;
      const bool seen = std::abs(dx) <= r && std::abs(dy) <= r;
      if (!seen || obs[layout_.local_view() + layout_.view_index(dx, dy)] >= 1.0f)
        unsafe |= next_to(dx, dy);
    }
  }
  return unsafe;
}

unsigned ActionMask::allowed(const float* obs) const {
  if (mode_ == MaskMode::kNone) return kAll;
  // The neighbours' map values: 1.0 for outside the grid, an obstacle,
  // another active UAV, or a cell at max_visits.
  unsigned open = 0;
  for (int a = 0; a < env::kNumActions; ++a) {
    if (neighbour_value(obs, a) < 1.0f) open |= 1u << a;
  }
  if (open == 0) return kAll;
  if (mode_ == MaskMode::kBlockedCells) return open;
  const unsigned unsafe =
      layout_.kind() == env::ObservationKind::Local ? unsafe_local(obs) : unsafe_paper(obs);
  const unsigned safe = open & ~unsafe;
  return safe != 0 ? safe : open;
}

void ActionMask::mask_column(unsigned allowed, float* column) {
  for (int a = 0; a < env::kNumActions; ++a) {
    if (!(allowed & (1u << a))) column[a] = kMaskedLogit;
  }
}

void ActionMask::apply(const float* obs, int n, float* logits) const {
  if (mode_ == MaskMode::kNone) return;
  const int d = layout_.size();
  for (int i = 0; i < n; ++i) {
    mask_column(allowed(obs + static_cast<std::ptrdiff_t>(i) * d),
                logits + static_cast<std::ptrdiff_t>(i) * env::kNumActions);
  }
}

void ActionMask::allowed_moves(const float* obs, int n, std::uint8_t* allowed_out) const {
  const int d = layout_.size();
  for (int i = 0; i < n; ++i) {
    allowed_out[i] = static_cast<std::uint8_t>(allowed(obs + static_cast<std::ptrdiff_t>(i) * d));
  }
}

void ActionMask::apply_allowed(const std::uint8_t* allowed_in, int n, float* logits) const {
  if (mode_ == MaskMode::kNone) return;
  for (int i = 0; i < n; ++i) {
    mask_column(allowed_in[i], logits + static_cast<std::ptrdiff_t>(i) * env::kNumActions);
  }
}

const char* mask_mode_name(MaskMode mode) {
  static constexpr const char* kNames[] = {"NO_MASK", "BLOCKED_CELLS", "SHIELD"};  // enum order
  return kNames[static_cast<int>(mode)];
}

}  // namespace swarmrl::learner
