// `swarmrl bench env`: environment throughput on one thread: an EnvBatch of
// the configured scenario (default: paper), uniformly random actions,
// observations written. Agent-steps are transitions (agents active at the
// start of a step). The headline figure divides by the thread's CPU time, so
// it is the throughput of one core even on a shared machine; the wall-clock
// figure is printed too. Last line: `env_agent_steps_per_s: N`.
#include <chrono>
#include <ctime>
#include <cstdio>
#include <iostream>
#include <vector>

#include "commands.h"
#include "env_batch.h"
#include "env_config.h"
#include "random_policy.h"

namespace swarmrl::cli {

Command add_bench_env_command(CLI::App& bench) {
  struct Options {
    ConfigOptions config;
    double seconds = 3;
    int envs = 64;
  };
  auto options = std::make_shared<Options>();
  Command command;
  command.app = bench.add_subcommand("env", "Env agent-steps per second on one core (random actions)");
  CLI::App& app = *command.app;
  add_config_options(app, options->config, /*required=*/false);
  app.add_option("--seconds", options->seconds, "Measuring time")
      ->check(CLI::Range(0.01, 3600.0))
      ->capture_default_str();
  app.add_option("--envs", options->envs, "Envs in the batch")->check(CLI::Range(1, 65536))->capture_default_str();
  command.run = [options] {
    const pb::Config config = load_resolved_config(options->config);
    const env::Scenario scenario = env::Scenario::from_config(config.env());
    env::EnvBatch batch(scenario, options->envs, 1);
    std::vector<std::int32_t> actions(batch.num_agents());
    env::Rng rng(2);
    const auto fill_actions = [&] {
      env::fill_random_actions(rng, actions.data(), static_cast<int>(actions.size()));
    };
    using Clock = std::chrono::steady_clock;
    long long agent_steps = 0, batch_steps = 0, episodes = 0;
    // Warm-up, then measure in chunks until the time is up.
    for (int i = 0; i < 100; ++i) {
      fill_actions();
      batch.step(actions.data());
    }
    const auto cpu_now = [] {
      timespec ts{};
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
      return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
    };
    const double cpu_start = cpu_now();
    const auto start = Clock::now();
    double elapsed = 0;
    while (elapsed < options->seconds) {
      for (int i = 0; i < 200; ++i) {
        fill_actions();
        batch.step(actions.data());
        const std::uint8_t* acted = batch.acted();
        for (int a = 0; a < batch.num_agents(); ++a) agent_steps += acted[a];
        episodes += static_cast<long long>(batch.finished().size());
      }
      batch_steps += 200;
      elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    }
    const double cpu = cpu_now() - cpu_start;
    std::printf("scenario: %dx%d, %d UAVs, %d obstacles, obs_size %d\n", scenario.width, scenario.height,
                scenario.num_uavs, scenario.num_obstacles, scenario.obs_size());
    std::printf("envs: %d (one thread)\nbatch_steps: %lld\nepisodes: %lld\nwall_seconds: %.3f\ncpu_seconds: %.3f\n",
                batch.num_envs(), batch_steps, episodes, elapsed, cpu);
    std::printf("mean_episode_length: %.2f\n", episodes ? static_cast<double>(batch_steps) * batch.num_envs() / episodes : 0.0);
    std::printf("agent_steps: %lld\nwall_agent_steps_per_s: %.0f\n", agent_steps, agent_steps / elapsed);
    std::printf("env_agent_steps_per_s: %.0f\n", agent_steps / cpu);
    return 0;
  };
  return command;
}

}  // namespace swarmrl::cli
