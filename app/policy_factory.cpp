#include "app/policy_factory.h"

#include <stdexcept>

#include "actor/checkpoint_policy.h"
#include "env/baseline_policy.h"
#include "env/random_policy.h"
#include "env/replan_policy.h"

namespace swarmrl::cli {

std::string policy_specs() {
  return "random, baseline, baseline-wind, baseline-replan, checkpoint:PATH";
}

std::unique_ptr<env::Policy> make_policy(const std::string& spec, const pb::Config& config,
                                         std::uint64_t seed, bool deterministic) {
  if (spec == "random") return std::make_unique<env::RandomPolicy>(seed);
  if (spec == "baseline")
    return std::make_unique<env::BaselinePolicy>(env::BaselinePolicy::Variant::Fixed);
  if (spec == "baseline-wind") {
    return std::make_unique<env::BaselinePolicy>(env::BaselinePolicy::Variant::Wind);
  }
  if (spec == "baseline-replan") return std::make_unique<env::ReplanPolicy>();
  // A trained policy: the checkpoint's model, checked against this config's scenario.
  const std::string prefix = "checkpoint:";
  if (spec.rfind(prefix, 0) == 0) {
    const std::string path = spec.substr(prefix.size());
    if (path.empty())
      throw std::invalid_argument("policy 'checkpoint:' needs a file: checkpoint:PATH");
    return std::make_unique<actor::CheckpointPolicy>(path, env::Scenario::from_config(config.env()),
                                                     deterministic, seed);
  }
  throw std::invalid_argument("unknown policy '" + spec + "'; expected one of: " + policy_specs());
}

}  // namespace swarmrl::cli
