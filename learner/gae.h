// Generalised advantage estimation (Schulman et al. 2016) over the segments
// of a fragment (see fragment.h for how segments end):
//   delta_t = c r_t + gamma * V(s_{t+1}) * (1 - terminal_t) - V(s_t)
//   A_t     = delta_t + gamma * lambda * (1 - end_t) * A_{t+1}
//   R_t     = A_t + V(s_t)   (the value target)
// where V(s_{t+1}) is the next transition's value inside a segment, the
// bootstrap value at a truncated end and 0 at a terminal end, and c the
// reward scale (ppo.reward_scale): the values V are in scaled units.
#pragma once

#include <cstddef>
#include <cstdint>

namespace swarmrl::learner {

// Returns false (writing nothing useful) if the last transition does not end
// a segment, i.e. the input is not a whole set of segments.
bool compute_gae(std::size_t n, const float* rewards, const float* values,
                 const std::uint8_t* terminated, const std::uint8_t* truncated,
                 const float* bootstrap_values, float gamma, float lambda, float reward_scale,
                 float* advantages, float* value_targets);

}  // namespace swarmrl::learner
