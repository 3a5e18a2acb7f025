// Invalid-action masking of the policy (model.action_mask): moves a UAV may
// not choose, decided from its own observation alone, so the actors, the
// learner's loss and evaluation all mask the same way without extra data on
// the wire. Both observation kinds: PAPER's surroundings and offsets, or
// LOCAL's view and nearest-neighbour slots (action_mask.cpp says where LOCAL
// cannot see every UAV and how the mask then errs on the safe side). A masked move gets a logit of
// kMaskedLogit: probability 0, and, being a constant, no gradient.
#pragma once

#include <cstdint>

#include "env/obs_layout.h"

namespace swarmrl::pb {
class ModelConfig;
}

namespace swarmrl::learner {

enum class MaskMode { kNone, kBlockedCells, kShield };

class ActionMask {
 public:
  static constexpr float kMaskedLogit = -1e4f;

  ActionMask() = default;
  ActionMask(MaskMode mode, const env::ObsLayout& layout) : mode_(mode), layout_(layout) {}
  static ActionMask from_config(const pb::ModelConfig& model, const env::ObsLayout& layout);

  MaskMode mode() const { return mode_; }

  // Which of the 4 moves are allowed for one observation (bit a = action a).
  unsigned allowed(const float* obs) const;
  // Masks `n` samples: obs row per sample (layout.size() floats), logits
  // column per sample (kNumActions floats each), in place.
  void apply(const float* obs, int n, float* logits) const;
  // The same in two halves, for the learner, whose samples are masked once
  // per epoch: allowed() of each of `n` obs rows, then the masking by them.
  void allowed_moves(const float* obs, int n, std::uint8_t* allowed) const;
  void apply_allowed(const std::uint8_t* allowed, int n, float* logits) const;

 private:
  static void mask_column(unsigned allowed, float* column);
  float neighbour_value(const float* obs, int a) const;
  static unsigned next_to(int dx, int dy);
  unsigned unsafe_paper(const float* obs) const;
  unsigned unsafe_local(const float* obs) const;

  MaskMode mode_ = MaskMode::kNone;
  env::ObsLayout layout_;
};

const char* mask_mode_name(MaskMode mode);  // "NO_MASK" | "BLOCKED_CELLS" | "SHIELD"

}  // namespace swarmrl::learner
