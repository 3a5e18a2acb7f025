// Env throughput (Google Benchmark): the paper scenario, random actions, one
// thread, observations written. items_per_second = agent-steps per second.
#include <benchmark/benchmark.h>

#include <vector>

#include "env/coverage_env.h"
#include "env/env_batch.h"
#include "env/random_policy.h"
#include "env/rng.h"

namespace {

using namespace swarmrl::env;

// EnvBatch::step with auto-reset (what an actor runs).
void BM_EnvBatchStep(benchmark::State& state) {
  EnvBatch batch(Scenario::paper(), static_cast<int>(state.range(0)), 1);
  std::vector<std::int32_t> actions(batch.num_agents());
  Rng rng(2);
  long long agent_steps = 0;
  for (auto _ : state) {
    fill_random_actions(rng, actions.data(), static_cast<int>(actions.size()));
    batch.step(actions.data());
    for (int a = 0; a < batch.num_agents(); ++a) agent_steps += batch.acted()[a];
    benchmark::DoNotOptimize(batch.observations());
  }
  state.SetItemsProcessed(agent_steps);
}
BENCHMARK(BM_EnvBatchStep)->Arg(1)->Arg(64);

// CoverageEnv reset alone (obstacles, connectivity, starts, observations).
void BM_EnvReset(benchmark::State& state) {
  const Scenario s = Scenario::paper();
  CoverageEnv env(s);
  std::vector<float> obs(s.num_uavs * s.obs_size());
  std::uint64_t seed = 0;
  for (auto _ : state) {
    env.reset(seed++, obs.data());
    benchmark::DoNotOptimize(obs.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EnvReset);

// Observation writing of both UAVs in a mid-episode state.
void BM_WriteObservations(benchmark::State& state) {
  const Scenario s = Scenario::paper();
  CoverageEnv env(s);
  std::vector<float> obs(s.num_uavs * s.obs_size());
  env.reset(3, obs.data());
  for (auto _ : state) {
    env.write_observations(obs.data());
    benchmark::DoNotOptimize(obs.data());
  }
  state.SetItemsProcessed(state.iterations() * s.num_uavs);
}
BENCHMARK(BM_WriteObservations);

}  // namespace

BENCHMARK_MAIN();
