// `swarmrl bench env`: environment throughput on one thread: an EnvBatch of
// the configured scenario (default: paper), uniformly random actions,
// observations written. Agent-steps are transitions (agents active at the
// start of a step). The headline figure divides by the thread's CPU time, so
// it is the throughput of one core even on a shared machine; the wall-clock
// figure is printed too. A scenario with dynamics on (ENV_SPEC.md
// "Dynamics") is measured beside itself with the dynamics off, in alternating
// chunks: `static_env_agent_steps_per_s` and `dynamic_over_static` (both
// --seconds long, so twice the time). Last line: `env_agent_steps_per_s: N`.
// The observation kind and sizes come from the config like every scenario
// field (--set env.observation=LOCAL --set env.view_radius=3 ...);
// bench/env_scaling.sh sweeps swarm sizes and grids with it.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>
#include <vector>

#include "app/commands.h"
#include "app/config_options.h"
#include "env/env_batch.h"
#include "env/random_policy.h"

namespace swarmrl::cli {
namespace {

double thread_cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// One measured batch: steps it in chunks of 200 batch steps with uniformly
// random actions, counting agent-steps and this thread's CPU time.
struct BenchRun {
  BenchRun(const env::Scenario& scenario, int envs)
      : batch(scenario, envs, 1), actions(batch.num_agents()) {}

  void step() {
    env::fill_random_actions(rng, actions.data(), static_cast<int>(actions.size()));
    batch.step(actions.data());
  }
  void warm_up() {
    for (int i = 0; i < 100; ++i) step();
  }
  void chunk() {
    using Clock = std::chrono::steady_clock;
    const double cpu_start = thread_cpu_now();
    const auto start = Clock::now();
    for (int i = 0; i < 200; ++i) {
      step();
      const std::uint8_t* acted = batch.acted();
      for (int a = 0; a < batch.num_agents(); ++a) agent_steps += acted[a];
      episodes += static_cast<long long>(batch.finished().size());
    }
    batch_steps += 200;
    cpu += thread_cpu_now() - cpu_start;
    elapsed += std::chrono::duration<double>(Clock::now() - start).count();
  }
  double rate() const { return agent_steps / cpu; }
  double mean_episode_length() const {
    return episodes ? static_cast<double>(batch_steps) * batch.num_envs() / episodes : 0.0;
  }

  env::EnvBatch batch;
  std::vector<std::int32_t> actions;
  env::Rng rng{2};
  long long agent_steps = 0, batch_steps = 0, episodes = 0;
  double cpu = 0, elapsed = 0;
};

}  // namespace

Command add_bench_env_command(CLI::App& bench) {
  struct Options : ConfigOptions {
    double seconds = 3;
    int envs = 64;
  };
  auto options = std::make_shared<Options>();
  Command command =
      make_command(bench, "env", "Env agent-steps per second on one core (random actions)");
  CLI::App& app = *command.app;
  add_config_options(app, *options, /*required=*/false);
  add_ranged_option(app, "--seconds", options->seconds, "Measuring time", 0.01, 3600.0);
  add_ranged_option(app, "--envs", options->envs, "Envs in the batch", 1, 65536);
  command.run = [options] {
    const pb::Config config = resolve_config(*options);
    const env::Scenario scenario = env::Scenario::from_config(config.env());
    const bool dynamic = scenario.dynamics_on();
    // A dynamic scenario is measured beside the same scenario with the
    // dynamics off, in alternating chunks of the same run, so the ratio does
    // not depend on what else the machine does meanwhile.
    env::Scenario static_scenario = scenario;
    static_scenario.wear_head = static_scenario.wear_cross = static_scenario.wear_tail = 0;
    static_scenario.wearout_max = 0;
    static_scenario.sudden_failure_prob = static_scenario.wind_shift_prob = 0;
    std::vector<std::unique_ptr<BenchRun>> runs;
    runs.push_back(std::make_unique<BenchRun>(scenario, options->envs));
    if (dynamic) runs.push_back(std::make_unique<BenchRun>(static_scenario, options->envs));
    for (auto& run : runs) run->warm_up();
    while (runs.front()->elapsed < options->seconds) {
      for (auto& run : runs) run->chunk();
    }
    const BenchRun& r = *runs.front();
    std::printf("scenario: %dx%d, %d UAVs, %d obstacles, observation %s, obs_size %d%s\n",
                scenario.width, scenario.height, scenario.num_uavs, scenario.num_obstacles,
                env::observation_kind_name(scenario.observation), scenario.obs_size(),
                dynamic ? ", dynamics on" : "");
    std::printf(
        "envs: %d (one thread)\nbatch_steps: %lld\nepisodes: %lld\nwall_seconds: "
        "%.3f\ncpu_seconds: %.3f\n",
        r.batch.num_envs(), r.batch_steps, r.episodes, r.elapsed, r.cpu);
    std::printf("mean_episode_length: %.2f\n", r.mean_episode_length());
    std::printf("agent_steps: %lld\nwall_agent_steps_per_s: %.0f\n", r.agent_steps,
                r.agent_steps / r.elapsed);
    if (dynamic) {
      const BenchRun& st = *runs.back();
      std::printf("static_mean_episode_length: %.2f\n", st.mean_episode_length());
      std::printf("static_env_agent_steps_per_s: %.0f\n", st.rate());
      std::printf("dynamic_over_static: %.3f\n", r.rate() / st.rate());
    }
    std::printf("env_agent_steps_per_s: %.0f\n", r.rate());
    return 0;
  };
  return command;
}

}  // namespace swarmrl::cli
