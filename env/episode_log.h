// The episode log of docs/environment.md ("Episode log", JSON Lines): one "episode"
// line at reset, one "step" line per step, one "end" line. Keys in the spec's
// order; floats (observations) in their shortest float32 round-trip form,
// doubles (rewards, conditions, wind, return) in their shortest double form.
#pragma once

#include <ostream>

#include "env/json_writer.h"
#include "env/rollout.h"

namespace swarmrl::env {

// The "scenario" key and object of an episode line (also what a replay
// compares a given scenario with).
void write_scenario(JsonWriter& j, const Scenario& s);

class EpisodeLogWriter final : public EpisodeSink {
 public:
  // log_obs: include the "obs" arrays (`--log-obs`).
  EpisodeLogWriter(std::ostream& out, bool log_obs) : out_(out), log_obs_(log_obs) {}

  void on_begin(const CoverageEnv& env, int episode, const float* obs) override;
  void on_step(const CoverageEnv& env, const StepResult& result, const float* obs) override;
  void on_end(const CoverageEnv& env, int episode) override;

 private:
  void write_obs(const CoverageEnv& env, const float* obs);
  void flush_line();

  std::ostream& out_;
  bool log_obs_;
  JsonWriter json_;
};

}  // namespace swarmrl::env
