// `swarmrl bench learner`: PPO update throughput of the learner in GFLOP/s
// (the GEMMs of forward and backward passes of both nets per minibatch)
// beside a plain Eigen GEMM of exactly the same shapes measured in the same
// run, and policy inference throughput (samples/s) as the actors run it.
// Last line: `learner_update_vs_gemm: R` (fraction of the plain GEMM rate).
// All rates are per second of this thread's CPU time (one core).
#include <Eigen/Core>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <vector>

#include "app/commands.h"
#include "app/config_options.h"
#include "env/rng.h"
#include "env/scenario.h"
#include "idl/config_io.h"
#include "learner/actor_critic.h"
#include "learner/trainer.h"

namespace swarmrl::cli {
namespace {

// Thread CPU time, not wall time: on a shared machine other processes steal
// the core, and the comparison with the GEMM must not depend on when they do.
struct CpuClock {
  using time_point = double;
  static double now() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }
};
double seconds_since(double t) { return CpuClock::now() - t; }

// A synthetic train batch of one-step segments with random observations.
learner::TrajectoryFragment synthetic_fragment(int n, int obs_size, int num_actions, std::uint64_t seed) {
  learner::TrajectoryFragment f;
  f.obs_size = obs_size;
  f.num_actions = num_actions;
  env::Rng rng(seed);
  std::vector<float> obs(obs_size), logits(num_actions, 0.0f);
  for (int i = 0; i < n; ++i) {
    for (auto& x : obs) x = rng.uniform01_float();
    const int a = static_cast<int>(rng.uniform_int(num_actions));
    const bool end = (i % 20) == 19 || i + 1 == n;
    f.push(obs.data(), a, rng.uniform01_float() - 0.5f, -1.3862944f, logits.data(), 0.0f, false, end, 0.0f);
  }
  return f;
}

// The GEMMs of one minibatch update, as plain Eigen products on the same shapes.
struct GemmReference {
  struct Layer {
    Eigen::MatrixXf w, a_prev, z, delta, dw, d_prev;
    bool first;
  };
  std::vector<Layer> layers;
  double flops = 0;

  GemmReference(const learner::ActorCritic& model, int m) {
    for (const learner::Mlp* mlp : {&model.policy(), &model.value()}) {
      for (int l = 0; l < mlp->num_layers(); ++l) {
        const int in = mlp->layer_in(l), out = mlp->layer_out(l);
        Layer layer{Eigen::MatrixXf::Random(out, in), Eigen::MatrixXf::Random(in, m), Eigen::MatrixXf(out, m),
                    Eigen::MatrixXf::Random(out, m), Eigen::MatrixXf(out, in), Eigen::MatrixXf(in, m), l == 0};
        flops += (l == 0 ? 4.0 : 6.0) * in * out * m;
        layers.push_back(std::move(layer));
      }
    }
  }
  void run() {
    for (auto& l : layers) {
      l.z.noalias() = l.w * l.a_prev;
      l.dw.noalias() = l.delta * l.a_prev.transpose();
      if (!l.first) l.d_prev.noalias() = l.w.transpose() * l.delta;
    }
  }
};

struct LearnerBenchOptions : ConfigOptions {
  int epochs = 4;
  double inference_seconds = 1.0;
};

}  // namespace

Command add_bench_learner_command(CLI::App& bench) {
  auto options = std::make_shared<LearnerBenchOptions>();
  Command command = make_command(bench, 
      "learner", "PPO update GFLOP/s beside a plain Eigen GEMM of the same shapes; policy inference samples/s");
  CLI::App& app = *command.app;
  add_config_options(app, *options, /*required=*/false);
  add_ranged_option(app, "--epochs", options->epochs, "PPO epochs over one train batch to time", 1,
                    1000);
  add_ranged_option(app, "--inference-seconds", options->inference_seconds,
                    "Measuring time of the inference part", 0.01, 3600.0);
  command.run = [options] {
    const int epochs = options->epochs;
    const pb::Config config =
        resolve_config(*options, [epochs](pb::Config& c) { c.mutable_ppo()->set_num_epochs(epochs); });
    const env::Scenario scenario = env::Scenario::from_config(config.env());
    const learner::PpoParams params = learner::PpoParams::from_config(config.ppo());
    const learner::ModelSpec spec =
        learner::ModelSpec::from_config(config);
    learner::Trainer trainer(spec, params, 1);
    const int m = params.minibatch_size;
    std::printf("model: %d -> [", spec.obs_size);
    for (std::size_t i = 0; i < spec.hidden_sizes.size(); ++i) std::printf("%s%d", i ? "," : "", spec.hidden_sizes[i]);
    std::printf("] -> %d (policy) and -> 1 (value), %lld parameters\n", spec.num_actions,
                static_cast<long long>(trainer.model().num_params()));
    std::printf("train batch: %d, minibatch: %d, epochs: %d\n", params.train_batch_size, m, params.num_epochs);

    const std::vector<learner::TrajectoryFragment> batch{
        synthetic_fragment(params.train_batch_size, spec.obs_size, spec.num_actions, 3)};
    trainer.train(batch);  // warm-up
    auto t0 = CpuClock::now();
    const learner::TrainStats stats = trainer.train(batch);
    const double train_s = seconds_since(t0);
    const double update_gflops = trainer.flops_per_update() * stats.num_updates / train_s / 1e9;

    GemmReference gemm(trainer.model(), m);
    gemm.run();
    int reps = 0;
    t0 = CpuClock::now();
    while (reps < stats.num_updates || seconds_since(t0) < 0.5) {
      gemm.run();
      ++reps;
    }
    const double gemm_gflops = gemm.flops * reps / seconds_since(t0) / 1e9;

    // Inference as a rollout worker runs it: one forward pass of both nets per env step.
    const int agents = config.actor().num_envs() * scenario.num_uavs;
    learner::InferenceModel inference(spec, agents);
    inference.set_weights(trainer.weights().data(),
                          static_cast<std::int64_t>(trainer.weights().size()), 1);
    std::vector<float> obs(static_cast<std::size_t>(agents) * spec.obs_size, 0.5f);
    long long samples = 0;
    t0 = CpuClock::now();
    while (seconds_since(t0) < options->inference_seconds) {
      for (int i = 0; i < 50; ++i) inference.evaluate(obs.data(), agents);
      samples += 50LL * agents;
    }
    const double inference_per_s = samples / seconds_since(t0);
    learner::InferenceModel single(spec, 1);
    single.set_weights(trainer.weights().data(),
                       static_cast<std::int64_t>(trainer.weights().size()), 1);
    long long singles = 0;
    t0 = CpuClock::now();
    while (seconds_since(t0) < options->inference_seconds / 2) {
      for (int i = 0; i < 200; ++i) single.evaluate(obs.data(), 1);
      singles += 200;
    }
    const double single_per_s = singles / seconds_since(t0);

    std::printf("learner_updates: %d in %.3f CPU s (%.0f agent-steps/s through the learner)\n", stats.num_updates,
                train_s, static_cast<double>(stats.num_samples) * params.num_epochs / train_s);
    std::printf("learner_update_gflops: %.2f\n", update_gflops);
    std::printf("eigen_gemm_same_shapes_gflops: %.2f\n", gemm_gflops);
    std::printf("inference_samples_per_s (batch %d, policy+value): %.0f\n", agents, inference_per_s);
    std::printf("inference_samples_per_s (batch 1, policy+value): %.0f\n", single_per_s);
    std::printf("learner_update_vs_gemm: %.2f\n", update_gflops / gemm_gflops);
    return 0;
  };
  return command;
}

}  // namespace swarmrl::cli
