// `swarmrl train`: PPO training of the shared UAV policy. `--local` samples
// with in-process rollout workers (one thread each) and trains in the same
// process; the distributed path (DDS actors) is a separate branch of run().
#include <CLI/CLI.hpp>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "actor/checkpoint_policy.h"
#include "actor/rollout_worker.h"
#include "app/commands.h"
#include "app/config_options.h"
#include "app/transport_flags.h"
#include "runtime/security/identity_check.h"
#include "env/eval_metrics.h"
#include "env/rollout.h"
#include "env/scenario.h"
#include "idl/config_io.h"
#include "learner/run_dir.h"
#include "learner/training_session.h"
#include "runtime/training/distributed_train.h"
#include "runtime/process/stop_signals.h"
#include "runtime/process/supervisor.h"

namespace swarmrl::cli {
namespace {

struct TrainOptions {
  ConfigOptions config;
  bool local = false;
  std::string run_name;
  std::string runs_dir = "runs";
  int iterations = -1;
  double time_budget_s = -1;
  std::int64_t timesteps = -1;
  long long seed = -1;
  bool resume = false;
  int actors = -1;                  // distributed: actor processes (actor.num_actors)
  TransportFlagValues transport;    // distributed: --transport/--domain/--discovery-server
  std::string actor_transport;      // distributed: the actors' vendor when it differs (mixed swarm)
};

std::string default_run_name(const std::string& config_path) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
  return std::filesystem::path(config_path).stem().string() + "-" + stamp;
}

// The config with --set and the flags that stand for config fields, resolved
// and validated: what the local trainer, or every process of a distributed
// run, trains with.
pb::Config resolved_config(const TrainOptions& o) {
  return resolve_config(o.config, [&o](pb::Config& config) {
    if (o.iterations >= 0) config.mutable_trainer()->set_iterations(o.iterations);
    if (o.time_budget_s >= 0) config.mutable_trainer()->set_time_budget_s(o.time_budget_s);
    if (o.timesteps >= 0) config.mutable_trainer()->set_timesteps_total(o.timesteps);
    if (o.seed >= 0) config.mutable_trainer()->set_seed(static_cast<std::uint64_t>(o.seed));
    if (o.actors > 0) config.mutable_actor()->set_num_actors(o.actors);
  });
}

// In-process sampling: actor.num_actors rollout workers, each in its own
// thread per round; fragments are assembled in worker order, so a seeded run
// is reproducible.
int run_local(const TrainOptions& o) {
  const pb::Config config = resolved_config(o);
  const env::Scenario scenario = env::Scenario::from_config(config.env());
  const std::string run_name = o.run_name.empty() ? default_run_name(o.config.config_path) : o.run_name;
  learner::SessionOptions session_options;
  session_options.run_dir = o.runs_dir + "/" + run_name;
  session_options.resume = o.resume;
  const learner::ModelSpec spec = learner::ModelSpec::from_config(config);
  learner::TrainingSession session(config, spec, session_options);

  std::vector<std::unique_ptr<actor::RolloutWorker>> workers;
  for (int i = 0; i < config.actor().num_actors(); ++i) {
    actor::RolloutConfig rc;
    rc.num_envs = config.actor().num_envs();
    rc.fragment_length = config.actor().fragment_length();
    rc.seed = config.trainer().seed();
    rc.actor_id = i;
    rc.max_steps_terminal = session.trainer().params().max_steps_terminal;
    workers.push_back(std::make_unique<actor::RolloutWorker>(scenario, spec, rc));
  }
  if (o.resume) {
    const auto& rngs = session.resumed_worker_rngs();
    for (std::size_t i = 0; i < workers.size(); ++i) {
      if (i < rngs.size()) workers[i]->set_rng_state(rngs[i]);
      workers[i]->restart_envs(static_cast<std::uint64_t>(session.iteration()));
    }
    std::cerr << "resuming " << session_options.run_dir << " at iteration " << session.iteration() << "\n";
  }
  std::cerr << "training " << session_options.run_dir << ": " << scenario.width << "x" << scenario.height
            << ", " << scenario.num_uavs << " UAVs, " << workers.size() << " local worker(s) x "
            << config.actor().num_envs() << " envs, model " << spec.obs_size << "->[";
  for (std::size_t i = 0; i < spec.hidden_sizes.size(); ++i) std::cerr << (i ? "," : "") << spec.hidden_sizes[i];
  std::cerr << "]->" << spec.num_actions << "\n";

  std::vector<learner::TrajectoryFragment> fragments;
  std::vector<learner::TrajectoryFragment> round(workers.size());
  while (!session.done()) {
    for (auto& w : workers) {
      w->set_weights(session.weights().data(), static_cast<std::int64_t>(session.weights().size()),
                     session.policy_version());
    }
    fragments.clear();
    std::int64_t counted = 0;  // agent- or env steps, as ppo.count_steps_by says
    while (counted < session.train_batch_size()) {
      if (workers.size() == 1) {
        workers[0]->sample(round[0]);
      } else {
        std::vector<std::thread> threads;
        for (std::size_t i = 0; i < workers.size(); ++i) {
          threads.emplace_back([&, i] { workers[i]->sample(round[i]); });
        }
        for (auto& t : threads) t.join();
      }
      for (auto& f : round) {
        counted += session.trainer().params().counted_steps(f);
        fragments.push_back(std::move(f));
        f = learner::TrajectoryFragment{};
      }
    }
    std::vector<env::Rng::State> rngs;
    for (const auto& w : workers) rngs.push_back(w->rng().state());
    session.train_iteration(fragments, std::nullopt, rngs);
  }
  if (!session.finish()) return 1;  // rows a full disk kept from being written: said
  std::cerr << "done: " << session.iteration() << " iterations, " << session.timesteps_total()
            << " agent-steps in " << static_cast<long>(session.elapsed_s()) << " s; run directory "
            << session_options.run_dir << "\n";
  // Evaluate the best checkpoint in-process, like `swarmrl eval --out RUN/eval`.
  const int episodes = config.trainer().eval_episodes();
  if (episodes > 0) {
    std::string ckpt = session_options.run_dir + "/checkpoints/best.ckpt";
    if (!std::filesystem::exists(ckpt)) ckpt = session_options.run_dir + "/checkpoints/latest.ckpt";
    actor::CheckpointPolicy policy(ckpt, scenario, false, config.trainer().seed());
    env::EvalMetrics metrics;
    env::run_episodes(scenario, policy, episodes, config.trainer().seed(), {&metrics});
    const std::filesystem::path eval_dir = std::filesystem::path(session_options.run_dir) / "eval";
    std::filesystem::create_directories(eval_dir);
    std::ofstream(eval_dir / "report.json") << env::report_json(metrics.report());
    std::ofstream(eval_dir / "config.pbtxt") << config::to_text(config);
    std::cout << "policy checkpoint:" << ckpt << ", " << episodes << " missions, seed " << config.trainer().seed()
              << "\n\n"
              << env::report_table(metrics.report()) << "\nreport: " << (eval_dir / "report.json").string()
              << "\n";
  }
  return 0;
}

// With DDS-Security on: the learner's and every actor's identity, each for
// its vendor, so a missing actor-K fails `train` now, not a child in a loop
// of restarts.
void check_identities(const pb::Config& config, const std::string& run, const TrainOptions& o) {
  const auto t = process::transport_options(config, run, o.transport.flags());
  if (t.security_dir.empty()) return;
  security::check_identity(t.security_dir, "learner", t.vendor);
  const std::string actor_vendor = o.actor_transport.empty() ? t.vendor : o.actor_transport;
  for (int k = 0; k < config.actor().num_actors(); ++k) {
    security::check_identity(t.security_dir, security::actor_identity(k), actor_vendor);
  }
}

// One learner and N actor processes of this binary over DDS, supervised.
int run_distributed(const TrainOptions& o) {
  process::StopSignals signals;  // before any child or DDS thread exists
  const pb::Config config = resolved_config(o);  // validated before any process starts
  process::DistributedTrainRequest r;
  r.run = o.run_name.empty() ? default_run_name(o.config.config_path) : o.run_name;
  r.runs_dir = o.runs_dir;
  r.resume = o.resume;
  r.actors = config.actor().num_actors();
  check_identities(config, r.run, o);  // every child's, before any child or run directory
  // Every child reads the resolved config the run directory holds.
  r.config_path = learner::RunDirectory::prepare(o.runs_dir + "/" + r.run, o.resume, config);
  r.transport_args = transport_flag_args(o.transport);
  r.actor_vendor = o.actor_transport;
  const int code = process::run_distributed_training(r, signals.flag());
  if (code != 0) return code == 130 ? 130 : 1;
  const std::string dir = o.runs_dir + "/" + r.run;
  // Evaluate the trained policy with `swarmrl eval` (a child, like the others).
  const int episodes = config.trainer().eval_episodes();
  if (episodes > 0) {
    std::string ckpt = dir + "/checkpoints/best.ckpt";
    if (!std::filesystem::exists(ckpt)) ckpt = dir + "/checkpoints/latest.ckpt";
    process::Supervisor eval(process::self_executable());
    const auto index = eval.add({"eval",
                                 {"eval", "--config", dir + "/config.pbtxt", "--policy", "checkpoint:" + ckpt,
                                  "--episodes", std::to_string(episodes), "--seed",
                                  std::to_string(config.trainer().seed()), "--out", dir + "/eval"},
                                 false});
    const int eval_code = eval.run(index, signals.flag());
    if (eval_code != 0) return eval_code == 130 ? 130 : 1;
  }
  std::cerr << "done: run directory " << dir << ", evaluation in " << dir << "/eval\n";
  return 0;
}

}  // namespace

Command add_train_command(CLI::App& parent) {
  auto options = std::make_shared<TrainOptions>();
  Command command = make_command(parent, "train", "Train the shared UAV policy with PPO");
  CLI::App& app = *command.app;
  add_config_options(app, options->config);
  app.add_flag("--local", options->local, "Sample with in-process rollout workers (no DDS)");
  app.add_option("--run", options->run_name, "Run name: writes RUNS_DIR/NAME/ (default: CONFIG-STEM-TIMESTAMP)");
  app.add_option("--runs-dir", options->runs_dir, "Directory of run directories")->capture_default_str();
  app.add_option("--iterations", options->iterations, "Stop after N iterations (trainer.iterations; 0: no limit)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--timesteps", options->timesteps,
                 "Stop after N agent-steps trained on (trainer.timesteps_total; 0: no limit)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--time-budget", options->time_budget_s,
                 "Stop after SEC seconds of training wall time (trainer.time_budget_s; 0: no limit)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--seed", options->seed, "Seed of the run (trainer.seed)")->check(CLI::NonNegativeNumber);
  app.add_flag("--resume", options->resume, "Continue the run NAME from its checkpoints/latest.ckpt");
  app.add_option("--actors", options->actors, "Distributed: actor processes to start (actor.num_actors)")
      ->check(CLI::Range(1, 256));
  add_transport_flags(app, options->transport);
  app.add_option("--actor-transport", options->actor_transport,
                 "Distributed: DDS vendor of the actors when it differs from the learner's (mixed swarm)")
      ->check(CLI::IsMember({"fastdds", "cyclonedds"}));
  command.run = [options] {
    if (options->resume && options->run_name.empty()) {
      throw std::invalid_argument("--resume needs --run NAME (the run to continue)");
    }
    options->config.memory_role = options->local ? MemoryRole::kLocalTraining : MemoryRole::kDistributedTraining;
    if (options->local) return run_local(*options);
    return run_distributed(*options);
  };
  return command;
}

}  // namespace swarmrl::cli
