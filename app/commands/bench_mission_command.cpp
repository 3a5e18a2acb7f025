// `swarmrl bench mission`: a fielded mission's step latency over DDS (the
// mission state out to every UAV process, every UAV's command back) for each
// swarm size, and the per-UAV policy inference measured beside it
// (docs/missions.md "Step latency").
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "actor/checkpoint_policy.h"
#include "app/commands.h"
#include "app/config_options.h"
#include "app/percentile.h"
#include "app/transport_flags.h"
#include "app/uav_launch.h"
#include "env/coverage_env.h"
#include "env/rollout.h"
#include "learner/checkpoint.h"
#include "runtime/training/distributed_train.h"
#include "runtime/mission/mission_process.h"
#include "runtime/process/stop_signals.h"
#include "runtime/process/supervisor.h"
#include "runtime/process/transport_config.h"

namespace swarmrl::cli {

namespace {

struct MissionBenchOptions {
  ConfigOptions config;
  std::vector<int> uavs{2, 4};
  int episodes = 50;
  std::string checkpoint;  // "": an untrained policy of the config's size
  int inference_calls = 2000;
  TransportFlagValues transport;
};

// A file removed when the bench ends, however it ends.
class TemporaryFile {
 public:
  explicit TemporaryFile(std::filesystem::path path) : path_(std::move(path)) {}
  ~TemporaryFile() {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Seconds per decision of one UAV (CheckpointPolicy::act_one, what each
// `swarmrl uav` computes per step) on the first observation of a mission.
std::vector<double> inference_seconds(const std::string& checkpoint, const pb::Config& config,
                                      int calls) {
  const env::Scenario scenario = env::Scenario::from_config(config.env());
  actor::CheckpointPolicy policy(checkpoint, scenario, /*deterministic=*/true, 1);
  env::CoverageEnv env(scenario);
  std::vector<float> obs(static_cast<std::size_t>(scenario.num_uavs) * scenario.obs_size());
  env.reset(env::rollout_seed(0, 0), obs.data());
  std::vector<double> seconds(static_cast<std::size_t>(calls));
  std::int64_t sum = 0;  // keeps the calls from being optimised away
  for (auto& s : seconds) {
    const auto t0 = std::chrono::steady_clock::now();
    sum += policy.act_one(obs.data(), scenario.num_uavs, 0);
    s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  if (sum < 0) std::printf("?\n");
  return seconds;
}

// One fielded mission of `num_uavs` UAV processes, greedy moves; prints the
// step latency and the inference time of that swarm size.
void bench_swarm(const MissionBenchOptions& o, int num_uavs, const std::atomic<bool>& stop) {
  // Over loopback unless a --set says otherwise, then the swarm size.
  ConfigOptions per_size = o.config;
  per_size.overrides.insert(per_size.overrides.begin(), "transport.loopback_only=true");
  per_size.overrides.push_back("env.num_uavs=" + std::to_string(num_uavs));
  const pb::Config config = resolve_config(per_size);
  const std::string mission =
      "bench_mission_" + std::to_string(::getpid()) + "_" + std::to_string(num_uavs);

  std::unique_ptr<TemporaryFile> untrained;
  std::string checkpoint = o.checkpoint;
  if (checkpoint.empty()) {
    untrained = std::make_unique<TemporaryFile>(std::filesystem::temp_directory_path() /
                                                (mission + ".ckpt"));
    learner::write_checkpoint(untrained->path().string(), learner::untrained_checkpoint(config, 1));
    checkpoint = untrained->path().string();
  }

  process::MissionSettings settings;
  settings.mission = mission;
  RunOptions run{.config = o.config, .run = mission, .transport = o.transport};
  settings.transport = run_transport(config, run, "swarmrl bench mission", "mission");
  settings.episodes = o.episodes;
  settings.record_step_latency = true;
  // Between processes of one host Fast DDS takes its shared-memory transport
  // when it is on; Cyclone carries these variable-size samples over UDP.
  const bool shm = settings.transport.vendor == "fastdds" && settings.transport.shared_memory;
  std::printf("swarm: %d UAV process(es) over %s, %s%s\n", num_uavs,
              settings.transport.vendor.c_str(), shm ? "shared memory" : "UDP",
              settings.transport.loopback_only ? ", loopback only" : "");

  process::Supervisor uavs(process::self_executable());
  const auto launched = std::chrono::steady_clock::now();
  launch_uavs({.config = per_size,
               .mission = mission,
               .checkpoint = checkpoint,
               .follow = {},
               .run_config = {},
               .seed = 0,
               .deterministic = true,
               .transport = o.transport},
              num_uavs, uavs);
  const process::MissionReport report = process::run_mission(config, settings, stop);
  uavs.stop_all();
  if (report.exit_code == 130) return;  // stopped (Ctrl-C): the command ends with 130
  if (report.exit_code != 0) {
    throw std::runtime_error("the mission of " + std::to_string(num_uavs) +
                             " UAVs ended with exit code " + std::to_string(report.exit_code));
  }
  std::vector<double> ms = report.step_latency_s;
  for (auto& v : ms) v *= 1e3;
  std::vector<double> inference = inference_seconds(checkpoint, config, o.inference_calls);
  for (auto& v : inference) v *= 1e3;
  const char* prefix = num_uavs == 1 ? "uav" : "uavs";
  std::printf("%s_%d_steps_timed: %zu (UAVs lost: %zu, deadlines missed: %llu)\n", prefix, num_uavs,
              ms.size(), report.lost.size(), static_cast<unsigned long long>(report.missed));
  std::printf("%s_%d_inference_p50_ms: %.4f\n", prefix, num_uavs, percentile(inference, 0.5));
  std::printf("%s_%d_inference_p99_ms: %.4f\n", prefix, num_uavs, percentile(inference, 0.99));
  std::printf("%s_%d_step_latency_p99_ms: %.3f\n", prefix, num_uavs, percentile(ms, 0.99));
  std::printf("%s_%d_step_latency_p50_ms: %.3f\n", prefix, num_uavs, percentile(ms, 0.5));
  // From the launch of the first UAV process until every UAV had joined
  // (discovery, matching, first health): how long a swarm of this size
  // takes to stand up.
  if (report.joined_at) {
    std::printf("%s_%d_join_s: %.3f\n", prefix, num_uavs,
                std::chrono::duration<double>(*report.joined_at - launched).count());
  }
  std::fflush(stdout);
}

}  // namespace

Command add_bench_mission_command(CLI::App& bench) {
  auto o = std::make_shared<MissionBenchOptions>();
  Command command = make_command(
      bench, "mission",
      "Fielded mission step latency (state out, every UAV's command back) and per-UAV inference");
  CLI::App& app = *command.app;
  add_config_options(app, o->config, /*required=*/false);
  app.add_option("--uavs", o->uavs, "Swarm sizes to measure, one mission each (env.num_uavs)")
      ->check(CLI::Range(1, env::kMaxUavs))
      ->capture_default_str();
  add_ranged_option(app, "--episodes", o->episodes, "Episodes per swarm size", 1, 10000);
  app.add_option("--checkpoint", o->checkpoint,
                 "Policy the UAVs fly (default: an untrained one of the config's size)")
      ->check(CLI::ExistingFile);
  add_ranged_option(app, "--inference-calls", o->inference_calls,
                    "Timed policy decisions per swarm size", 10, 10'000'000);
  add_transport_flags(app, o->transport);
  command.run = [o] {
    process::StopSignals signals;  // before any child or DDS thread exists
    for (const int n : o->uavs) {
      bench_swarm(*o, n, signals.flag());
      if (signals.flag().load()) return 130;
    }
    return 0;
  };
  return command;
}

}  // namespace swarmrl::cli
