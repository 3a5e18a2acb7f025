// swarmrl.write_checkpoint: another trainer's networks (e.g. PyTorch's) as a
// swarmrl checkpoint, so `swarmrl eval --policy checkpoint:PATH` flies them.
// The layer layout of the flat weight vector (learner/mlp.h: per layer W
// column-major, then b; policy net, then value net) stays known in C++ only.
#include <string>

#include "learner/actor_critic.h"
#include "learner/checkpoint.h"
#include "python/bindings.h"

namespace swarmrl::python {
namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

// Copies (W, b) pairs, W as (out, in) like torch.nn.Linear.weight, into
// `params` at the net's offsets.
void pack(const learner::Mlp& net, const py::list& layers, const std::string& name, float* params) {
  if (static_cast<int>(py::len(layers)) != net.num_layers()) {
    throw std::invalid_argument(
        name + ": " + std::to_string(py::len(layers)) + " layers; the config's model has " +
        std::to_string(net.num_layers()) + " (model.hidden_sizes, then the output layer)");
  }
  for (int l = 0; l < net.num_layers(); ++l) {
    const py::tuple pair = layers[l].cast<py::tuple>();
    if (pair.size() != 2)
      throw std::invalid_argument(name + "[" + std::to_string(l) + "]: expected (W, b)");
    const FloatArray w = pair[0].cast<FloatArray>();
    const FloatArray b = pair[1].cast<FloatArray>();
    const int out = net.layer_out(l), in = net.layer_in(l);
    const std::string where = name + "[" + std::to_string(l) + "]";
    if (w.ndim() != 2 || w.shape(0) != out || w.shape(1) != in) {
      throw std::invalid_argument(where + " W: expected shape (" + std::to_string(out) + ", " +
                                  std::to_string(in) + ") = (out, in)");
    }
    if (b.ndim() != 1 || b.shape(0) != out) {
      throw std::invalid_argument(where + " b: expected shape (" + std::to_string(out) + ",)");
    }
    float* dst_w = params + net.weight_offset(l);
    for (int i = 0; i < out; ++i) {
      for (int j = 0; j < in; ++j) dst_w[static_cast<std::size_t>(j) * out + i] = w.at(i, j);
    }
    std::copy_n(b.data(), out, params + net.bias_offset(l));
  }
}

void write(const std::string& path, const std::optional<std::string>& config,
           const std::vector<std::string>& overrides, const py::list& policy, const py::list& value,
           std::int64_t timesteps, int iteration) {
  const pb::Config resolved = resolve(config, overrides);
  // An untrained checkpoint of the config carries everything but the weights
  // (config, hash, sizes, a fresh optimiser state, an identity filter).
  pb::Checkpoint checkpoint = learner::untrained_checkpoint(resolved, 0);
  const learner::ActorCritic model(learner::ModelSpec::from_config(resolved));
  std::vector<float> params(checkpoint.weights().begin(), checkpoint.weights().end());
  pack(model.policy(), policy, "policy", params.data());
  pack(model.value(), value, "value", params.data() + model.value_offset());
  checkpoint.mutable_weights()->Assign(params.begin(), params.end());
  checkpoint.set_timesteps_total(timesteps);
  checkpoint.set_iteration(iteration);
  checkpoint.set_policy_version(iteration);
  learner::write_checkpoint(path, checkpoint);
}

}  // namespace

void bind_checkpoint_export(py::module_& m) {
  m.def("write_checkpoint", &write, py::arg("path"), py::arg("config") = py::none(),
        py::arg("overrides") = std::vector<std::string>{}, py::arg("policy"), py::arg("value"),
        py::arg("timesteps") = 0, py::arg("iteration") = 0,
        R"doc(Writes a swarmrl checkpoint of networks trained elsewhere.

policy, value: lists of (W, b) per layer, W float32 (out, in) as
torch.nn.Linear.weight, for the model of the resolved config (its
model.hidden_sizes and activation; the policy's output has 4 logits, the
value's 1). ValueError names a layer whose shape does not fit.)doc");
}

}  // namespace swarmrl::python
