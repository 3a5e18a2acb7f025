// The `swarmrl` Python module: import swarmrl (PYTHONPATH=build/release/python).
// docs/python.md describes it.
#include <stdexcept>

#include "env/scenario.h"
#include "idl/config_io.h"
#include "learner/checkpoint.h"
#include "python/bindings.h"

namespace swarmrl::python {

PYBIND11_MODULE(swarmrl, m) {
  m.doc() =
      "swarmrl's coverage env (NumPy vector env, PettingZoo-style parallel env) and "
      "checkpoint policies; see docs/python.md";
  // Bad input (a config, an override, an action, a checkpoint) is the
  // caller's error: ValueError with the command line's message.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const config::ConfigError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const env::ScenarioError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const learner::CheckpointError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  m.attr("num_actions") = env::kNumActions;
  m.attr("action_names") = py::make_tuple("N", "E", "S", "W");
  bind_config(m);
  bind_vec_env(m);
  bind_parallel_env(m);
  bind_policy(m);
  bind_checkpoint_export(m);
}

}  // namespace swarmrl::python
