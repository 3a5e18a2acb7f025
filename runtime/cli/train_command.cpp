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

#include "commands.h"
#include "distributed_train.h"
#include "stop_signals.h"
#include "supervisor.h"
#include "transport_flags.h"
#include "config_io.h"
#include "checkpoint_policy.h"
#include "eval_metrics.h"
#include "rollout.h"
#include "rollout_worker.h"
#include "scenario.h"
#include "training_session.h"

namespace swarmrl::cli {
namespace {

struct TrainOptions {
  ConfigOptions config;
  bool local = false;
  std::string run_name;
  std::string runs_dir = "runs";
  int iterations = -1;
  double time_budget_s = -1;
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

// The config with the command-line overrides, resolved.
pb::Config resolved_config(const TrainOptions& o) {
  pb::Config config = config::load_config(o.config.config_path, o.config.overrides);
  if (o.iterations >= 0) config.mutable_trainer()->set_iterations(o.iterations);
  if (o.time_budget_s >= 0) config.mutable_trainer()->set_time_budget_s(o.time_budget_s);
  if (o.seed >= 0) config.mutable_trainer()->set_seed(static_cast<std::uint64_t>(o.seed));
  config::resolve_defaults(config);
  const auto& a = config.actor();
  if (a.num_envs() < 1 || a.num_envs() > 4096) {
    throw std::invalid_argument("actor.num_envs: " + std::to_string(a.num_envs()) + "; expected 1 to 4096");
  }
  if (a.fragment_length() < 1 || a.fragment_length() > 100000) {
    throw std::invalid_argument("actor.fragment_length: " + std::to_string(a.fragment_length()) +
                                "; expected 1 to 100000");
  }
  if (a.num_actors() < 1 || a.num_actors() > 256) {
    throw std::invalid_argument("actor.num_actors: " + std::to_string(a.num_actors()) + "; expected 1 to 256");
  }
  if (config.trainer().iterations() == 0 && config.trainer().time_budget_s() <= 0) {
    throw std::invalid_argument(
        "trainer.iterations is 0 (no limit) and no time budget: the run would never stop; "
        "set --iterations N or --time-budget SEC");
  }
  return config;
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
  learner::TrainingSession session(config, scenario.obs_size(), env::kNumActions, session_options);

  const learner::ModelSpec spec =
      learner::ModelSpec::from_config(config);
  std::vector<std::unique_ptr<actor::RolloutWorker>> workers;
  for (int i = 0; i < config.actor().num_actors(); ++i) {
    actor::RolloutConfig rc;
    rc.num_envs = config.actor().num_envs();
    rc.fragment_length = config.actor().fragment_length();
    rc.seed = config.trainer().seed();
    rc.actor_id = i;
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
    for (auto& w : workers) w->set_weights(session.weights(), session.policy_version());
    fragments.clear();
    std::size_t transitions = 0;
    while (transitions < static_cast<std::size_t>(session.train_batch_size())) {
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
        transitions += f.size();
        fragments.push_back(std::move(f));
        f = learner::TrajectoryFragment{};
      }
    }
    std::vector<learner::Rng::State> rngs;
    for (const auto& w : workers) rngs.push_back(w->rng().state());
    session.train_iteration(fragments, learner::MetricsRow{}, rngs);
  }
  session.finish();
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

// One learner and N actor processes of this binary over DDS, supervised.
int run_distributed(const TrainOptions& o) {
  process::StopSignals signals;  // before any child or DDS thread exists
  const pb::Config config = resolved_config(o);  // validate before starting processes
  process::DistributedTrainRequest r;
  r.config_path = o.config.config_path;
  r.overrides = o.config.overrides;
  r.overrides.push_back("trainer.iterations=" + std::to_string(config.trainer().iterations()));
  r.overrides.push_back("trainer.time_budget_s=" + std::to_string(config.trainer().time_budget_s()));
  r.overrides.push_back("trainer.seed=" + std::to_string(config.trainer().seed()));
  r.run = o.run_name.empty() ? default_run_name(o.config.config_path) : o.run_name;
  r.runs_dir = o.runs_dir;
  r.resume = o.resume;
  r.actors = o.actors > 0 ? o.actors : config.actor().num_actors();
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
  Command command;
  command.app = parent.add_subcommand("train", "Train the shared UAV policy with PPO");
  CLI::App& app = *command.app;
  add_config_options(app, options->config);
  app.add_flag("--local", options->local, "Sample with in-process rollout workers (no DDS)");
  app.add_option("--run", options->run_name, "Run name: writes RUNS_DIR/NAME/ (default: CONFIG-STEM-TIMESTAMP)");
  app.add_option("--runs-dir", options->runs_dir, "Directory of run directories")->capture_default_str();
  app.add_option("--iterations", options->iterations, "Stop after N iterations (trainer.iterations; 0: no limit)")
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
    if (options->local) return run_local(*options);
    return run_distributed(*options);
  };
  return command;
}

}  // namespace swarmrl::cli
