// Builds the env::Policy a `--policy SPEC` names, for rollout, eval and render.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "env/policy.h"
#include "idl/swarmrl.pb.h"

namespace swarmrl::cli {

// SPEC: random | baseline | baseline-wind | baseline-replan (and, from the learner,
// checkpoint:PATH). Throws std::invalid_argument naming the valid specs for
// anything else. `seed` seeds stochastic policies.
// `deterministic`: a checkpoint policy acts greedily instead of sampling.
std::unique_ptr<env::Policy> make_policy(const std::string& spec, const pb::Config& config,
                                         std::uint64_t seed, bool deterministic = false);

// "random, baseline, baseline-wind, baseline-replan, checkpoint:PATH" (for help texts).
std::string policy_specs();

}  // namespace swarmrl::cli
