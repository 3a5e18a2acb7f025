#include "env/random_policy.h"

namespace swarmrl::env {

void fill_random_actions(Rng& rng, std::int32_t* actions, int n) {
  std::uint64_t bits = 0;
  int left = 0;
  for (int i = 0; i < n; ++i) {
    if (left == 0) {
      bits = rng.next();
      left = 32;
    }
    actions[i] = static_cast<std::int32_t>(bits & 3);
    bits >>= 2;
    --left;
  }
}

void RandomPolicy::act(const CoverageEnv& env, const float* /*obs*/, std::int32_t* actions) {
  for (int i = 0; i < env.num_uavs(); ++i) {
    actions[i] = static_cast<std::int32_t>(rng_.uniform_int(kNumActions));
  }
}

}  // namespace swarmrl::env
