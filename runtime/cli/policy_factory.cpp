#include "policy_factory.h"

#include <stdexcept>

#include "baseline_policy.h"
#include "random_policy.h"

namespace swarmrl::cli {

std::string policy_specs() { return "random, baseline, baseline-wind"; }

std::unique_ptr<env::Policy> make_policy(const std::string& spec, const pb::Config& /*config*/,
                                         std::uint64_t seed) {
  if (spec == "random") return std::make_unique<env::RandomPolicy>(seed);
  if (spec == "baseline") return std::make_unique<env::BaselinePolicy>(env::BaselinePolicy::Variant::Fixed);
  if (spec == "baseline-wind") {
    return std::make_unique<env::BaselinePolicy>(env::BaselinePolicy::Variant::Wind);
  }
  // Learned policies: `checkpoint:PATH` is added here by the learner (it needs
  // `config` for the model and the observation size).
  throw std::invalid_argument("unknown policy '" + spec + "'; expected one of: " + policy_specs());
}

}  // namespace swarmrl::cli
