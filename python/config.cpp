#include <google/protobuf/util/json_util.h>

#include "app/config_options.h"
#include "idl/config_io.h"
#include "python/bindings.h"

namespace swarmrl::python {

pb::Config resolve(const std::optional<std::string>& config,
                   const std::vector<std::string>& overrides) {
  cli::ConfigOptions options;
  options.config_path = config.value_or("");
  if (config) {
    // The check `--config` makes on the command line (add_config_options),
    // with its message, before the file is read.
    std::string path = *config;
    const std::string error = CLI::ExistingFile(path);
    if (!error.empty()) throw std::invalid_argument("config: " + error);
  }
  options.overrides = overrides;
  return cli::resolve_config(options);
}

py::object box_space(float low, float high, int size) {
  try {
    return py::module_::import("gymnasium.spaces")
        .attr("Box")(low, high, py::make_tuple(size), py::module_::import("numpy").attr("float32"));
  } catch (const py::error_already_set&) {
    // gymnasium is optional: the same attributes on a plain object.
  }
  return py::module_::import("types").attr("SimpleNamespace")(
      py::arg("shape") = py::make_tuple(size), py::arg("dtype") = py::dtype::of<float>(),
      py::arg("low") = low, py::arg("high") = high);
}

py::object discrete_space(int n) {
  try {
    return py::module_::import("gymnasium.spaces").attr("Discrete")(n);
  } catch (const py::error_already_set&) {
  }
  return py::module_::import("types").attr("SimpleNamespace")(
      py::arg("n") = n, py::arg("shape") = py::tuple(),
      py::arg("dtype") = py::dtype::of<std::int64_t>(), py::arg("low") = 0,
      py::arg("high") = n - 1);
}

py::array bool_view(const std::uint8_t* data, std::vector<py::ssize_t> shape, py::handle owner) {
  py::array out(py::dtype("bool"), std::move(shape), data, owner);
  py::detail::array_proxy(out.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return out;
}

namespace {

// The resolved config as a dict (protobuf's JSON mapping, field names as in
// the .proto, every field present), for Python code that needs its values.
py::object config_dict(const std::optional<std::string>& config,
                       const std::vector<std::string>& overrides) {
  const pb::Config resolved = resolve(config, overrides);
  google::protobuf::util::JsonPrintOptions options;
  options.always_print_primitive_fields = true;
  options.preserve_proto_field_names = true;
  std::string json;
  const auto status = google::protobuf::util::MessageToJsonString(resolved, &json, options);
  if (!status.ok()) throw std::runtime_error("config as JSON: " + status.ToString());
  return py::module_::import("json").attr("loads")(json);
}

}  // namespace

void bind_config(py::module_& m) {
  m.def("resolve_config", &config_dict, py::arg("config") = py::none(),
        py::arg("overrides") = std::vector<std::string>{},
        "The config `swarmrl <command> --config CONFIG --set ...` runs with, as a dict\n"
        "(every default filled in, validated). ValueError names a bad field.");
  m.def(
      "config_text",
      [](const std::optional<std::string>& config, const std::vector<std::string>& overrides) {
        return config::to_text(resolve(config, overrides));
      },
      py::arg("config") = py::none(), py::arg("overrides") = std::vector<std::string>{},
      "The resolved config in protobuf text format (what a run writes as config.pbtxt).");
}

}  // namespace swarmrl::python
