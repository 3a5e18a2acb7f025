// Uniformly random actions from our own deterministic RNG.
#pragma once

#include <cstdint>

#include "env/policy.h"
#include "env/rng.h"

namespace swarmrl::env {

// `n` uniformly random actions, 32 of them from each 64-bit draw of `rng`:
// the cheap action source of the env benchmarks, so that they time the env.
void fill_random_actions(Rng& rng, std::int32_t* actions, int n);

class RandomPolicy final : public Policy {
 public:
  explicit RandomPolicy(std::uint64_t seed) : rng_(mix64(seed ^ 0x7261'6e64'6f6dULL)) {}
  void act(const CoverageEnv& env, const float* obs, std::int32_t* actions) override;

 private:
  Rng rng_;
};

}  // namespace swarmrl::env
