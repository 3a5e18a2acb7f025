// What the files of the swarmrl Python module share: one bind_* function per
// face (module.cpp calls them), the config path they all take (the command
// line's resolve_config), and the spaces they describe their data with.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "idl/swarmrl.pb.h"

namespace swarmrl::python {

namespace py = pybind11;

// `config` (a configs/*.pbtxt path; None: the paper defaults) and `--set`-style
// overrides, resolved and validated by cli::resolve_config, the command
// line's one path; its exceptions become ValueError (module.cpp).
pb::Config resolve(const std::optional<std::string>& config,
                   const std::vector<std::string>& overrides);

// gymnasium.spaces.Box / Discrete when gymnasium is importable, else a
// types.SimpleNamespace with the same attributes (shape, dtype, low, high, n).
py::object box_space(float low, float high, int size);
py::object discrete_space(int n);

// A NumPy array over memory that `owner` keeps alive (no copy), read-only.
template <typename T>
py::array view(const T* data, std::vector<py::ssize_t> shape, py::handle owner) {
  py::array out(py::dtype::of<T>(), std::move(shape), data, owner);
  py::detail::array_proxy(out.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return out;
}
// The same over bytes that hold 0 or 1, as NumPy bools (one byte each).
py::array bool_view(const std::uint8_t* data, std::vector<py::ssize_t> shape, py::handle owner);

void bind_config(py::module_& m);
void bind_vec_env(py::module_& m);
void bind_parallel_env(py::module_& m);
void bind_policy(py::module_& m);
void bind_checkpoint_export(py::module_& m);

}  // namespace swarmrl::python
