#include "random_policy.h"

namespace swarmrl::env {

void RandomPolicy::act(const CoverageEnv& env, const float* /*obs*/, std::int32_t* actions) {
  for (int i = 0; i < env.num_uavs(); ++i) {
    actions[i] = static_cast<std::int32_t>(rng_.uniform_int(kNumActions));
  }
}

}  // namespace swarmrl::env
