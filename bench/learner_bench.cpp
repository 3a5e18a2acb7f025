// Google Benchmark of the learner's hot paths: MLP forward and backward of
// the paper's network on a minibatch, one PPO minibatch update, and actor
// inference. items_per_second = samples; the GFLOP/s figure beside a plain
// GEMM is `swarmrl bench learner`.
#include <benchmark/benchmark.h>

#include <vector>

#include "env/rng.h"
#include "learner/actor_critic.h"
#include "learner/mlp.h"
#include "learner/trainer.h"

namespace swarmrl::learner {
namespace {

constexpr int kObs = 135;  // paper scenario

std::vector<float> random_input(int n, std::uint64_t seed) {
  env::Rng rng(seed);
  std::vector<float> x(static_cast<std::size_t>(n) * kObs);
  for (auto& v : x) v = rng.uniform01_float();
  return x;
}

void BM_MlpForward(benchmark::State& state) {
  const int batch = static_cast<int>(state.range(0));
  const Mlp mlp(kObs, {256, 256}, 4, Activation::kTanh);
  std::vector<float> params(mlp.num_params());
  env::Rng rng(1);
  mlp.init(params.data(), rng, 1.0f, 0.01f);
  const auto x = random_input(batch, 2);
  MlpWorkspace<float> ws(mlp, batch);
  for (auto _ : state) {
    mlp_forward(mlp, params.data(), x.data(), batch, ws);
    benchmark::DoNotOptimize(ws.output());
  }
  state.SetItemsProcessed(state.iterations() * batch);
  state.counters["GFLOP/s"] = benchmark::Counter(2.0 * mlp.macs_per_sample() * batch * state.iterations() / 1e9,
                                                 benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MlpForward)->Arg(1)->Arg(16)->Arg(128)->Arg(512);

void BM_MlpForwardBackward(benchmark::State& state) {
  const int batch = static_cast<int>(state.range(0));
  const Mlp mlp(kObs, {256, 256}, 4, Activation::kTanh);
  std::vector<float> params(mlp.num_params()), grad(mlp.num_params());
  env::Rng rng(1);
  mlp.init(params.data(), rng, 1.0f, 0.01f);
  const auto x = random_input(batch, 2);
  std::vector<float> d_out(static_cast<std::size_t>(batch) * 4, 0.01f);
  MlpWorkspace<float> ws(mlp, batch);
  for (auto _ : state) {
    mlp_forward(mlp, params.data(), x.data(), batch, ws);
    mlp_backward(mlp, params.data(), x.data(), batch, d_out.data(), ws, grad.data());
    benchmark::DoNotOptimize(grad.data());
  }
  state.SetItemsProcessed(state.iterations() * batch);
}
BENCHMARK(BM_MlpForwardBackward)->Arg(128)->Arg(512);

void BM_PpoIteration(benchmark::State& state) {
  // One PPO iteration (GAE, 1 epoch of minibatch updates) on a 4000-step batch.
  PpoParams p;
  p.num_epochs = 1;
  p.minibatch_size = static_cast<int>(state.range(0));
  Trainer trainer({kObs, 4, {256, 256}, Activation::kTanh, {}}, p, 1);
  TrajectoryFragment f;
  f.obs_size = kObs;
  f.num_actions = 4;
  const auto x = random_input(p.train_batch_size, 3);
  const float logits[4] = {0, 0, 0, 0};
  for (int i = 0; i < p.train_batch_size; ++i) {
    f.push(x.data() + static_cast<std::size_t>(i) * kObs, i % 4, 0.1f * (i % 7), -1.3862944f, logits, 0.0f,
           false, i % 50 == 49 || i + 1 == p.train_batch_size, 0.0f);
  }
  const std::vector<TrajectoryFragment> batch{f};
  for (auto _ : state) benchmark::DoNotOptimize(trainer.train(batch));
  state.SetItemsProcessed(state.iterations() * p.train_batch_size);
}
BENCHMARK(BM_PpoIteration)->Arg(128)->Unit(benchmark::kMillisecond);

void BM_ActorInference(benchmark::State& state) {
  const int agents = static_cast<int>(state.range(0));
  const ModelSpec spec{kObs, 4, {256, 256}, Activation::kTanh, {}};
  InferenceModel model(spec, agents);
  model.set_weights(ActorCritic(spec).initial_params(1), 1);
  const auto x = random_input(agents, 4);
  for (auto _ : state) {
    model.evaluate(x.data(), agents);
    benchmark::DoNotOptimize(model.values());
  }
  state.SetItemsProcessed(state.iterations() * agents);
}
BENCHMARK(BM_ActorInference)->Arg(1)->Arg(16)->Arg(64);

}  // namespace
}  // namespace swarmrl::learner

BENCHMARK_MAIN();
