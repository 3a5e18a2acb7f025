#include "tests/architecture/include_graph.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <optional>
#include <string_view>

namespace swarmrl::architecture {
namespace fs = std::filesystem;
namespace {

// Layers, bottom first; a file may include its own layer and those below.
// bench/ and tests/ sit above everything (they may include any layer).
struct Layer {
  const char* folder;
  int rank;
};
constexpr std::array<Layer, 17> kLayers{{
    {"idl/", 0},
    {"env/", 1},
    {"learner/", 2},
    {"actor/", 3},
    // Inside runtime/: the vendor-free interface, then the backends, then
    // the processes over the interface.
    {"runtime/transport/", 4},
    // DDS-Security files (OpenSSL, no DDS): used by the backends and above.
    {"runtime/security/", 5},
    {"runtime/fastdds/", 6},
    {"runtime/cyclonedds/", 6},
    // Process lifecycle, then distributed training, then fielded missions
    // (whose UAVs may follow a training run's weights), then the monitor's
    // views of both.
    {"runtime/process/", 7},
    {"runtime/training/", 8},
    {"runtime/mission/", 9},
    {"runtime/monitor/", 10},
    // A rogue participant for chaos tests (swarmrl flood): over the transport.
    {"runtime/chaos/", 10},
    {"app/", 11},
    // The Python module: the env and the policy, read with the command
    // line's config options (app/config_options.h).
    {"python/", 12},
    {"bench/", 13},
    {"tests/", 13},
}};

const Layer* layer_of(const std::string& path) {
  for (const auto& l : kLayers) {
    if (path.starts_with(l.folder)) return &l;
  }
  return nullptr;
}

// Headers that exist only in the build tree, under the same qualified names.
bool generated_header(const std::string& target) {
  // protoc writes idl/<name>.pb.h for every idl/<name>.proto.
  const bool protobuf = target.starts_with("idl/") && target.ends_with(".pb.h") &&
                        target.find('/', 4) == std::string::npos;
  return protobuf || target.starts_with("runtime/fastdds/generated/") ||
         target.starts_with("runtime/cyclonedds/generated/");
}

// The folder that owns an internal/ header: "runtime/fastdds/" for
// "runtime/fastdds/internal/qos.h"; empty if the header is public.
std::string internal_owner(const std::string& target) {
  const auto pos = target.find("/internal/");
  return pos == std::string::npos ? std::string() : target.substr(0, pos + 1);
}

struct IncludeLine {
  bool quoted;  // "..." rather than <...>
  std::string target;
};

// `#include "x"` or `#include <x>`, blanks allowed around the '#'. (Not
// std::regex: g++ 12 warns inside it under the sanitizers, and CI fails on
// warnings.)
std::optional<IncludeLine> parse_include(std::string_view text) {
  const auto skip_blanks = [&text] {
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  };
  skip_blanks();
  if (!text.starts_with('#')) return std::nullopt;
  text.remove_prefix(1);
  skip_blanks();
  if (!text.starts_with("include")) return std::nullopt;
  text.remove_prefix(7);
  skip_blanks();
  if (text.empty() || (text.front() != '"' && text.front() != '<')) return std::nullopt;
  const bool quoted = text.front() == '"';
  text.remove_prefix(1);
  const auto end = text.find_first_of(">\"");
  if (end == std::string_view::npos || end == 0) return std::nullopt;
  return IncludeLine{quoted, std::string(text.substr(0, end))};
}

}  // namespace

std::vector<std::string> project_sources(const fs::path& root) {
  std::vector<std::string> out;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name == "build" || name == "runs" || name.starts_with("."))) {
      it.disable_recursion_pending();
      continue;
    }
    const auto ext = it->path().extension();
    if (it->is_regular_file() && (ext == ".h" || ext == ".cpp")) {
      out.push_back(fs::relative(it->path(), root).generic_string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Violation> check_include(const std::string& file, int line, const std::string& target,
                                     const fs::path& root) {
  std::vector<Violation> out;
  if (!generated_header(target) && !fs::exists(root / target)) {
    out.push_back(
        {file, line,
         "#include \"" + target + "\" is not path-qualified (no such file from the root)"});
    return out;
  }
  const Layer* from = layer_of(file);
  const Layer* to = layer_of(target);
  if (from && to && to->rank > from->rank) {
    std::string a = from->folder, b = to->folder;
    a.pop_back();
    b.pop_back();
    out.push_back(
        {file, line, a + " may not include " + b + " (" + target + "): arrows point down"});
  }
  if (from && to && from->rank == to->rank && std::string(from->folder) != to->folder) {
    out.push_back(
        {file, line,
         std::string(from->folder) + " and " + to->folder + " are siblings (" + target + ")"});
  }
  const std::string owner = internal_owner(target);
  if (!owner.empty() && !file.starts_with(owner) && !file.starts_with("tests/" + owner)) {
    out.push_back({file, line, target + " is internal to " + owner});
  }
  return out;
}

std::vector<Violation> check_system_include(const std::string& file, int line,
                                            const std::string& target) {
  struct Vendor {
    const char* prefix;
    const char* backend;
  };
  static constexpr std::array<Vendor, 4> kVendors{{{"fastdds/", "runtime/fastdds/"},
                                                   {"fastrtps/", "runtime/fastdds/"},
                                                   {"fastcdr/", "runtime/fastdds/"},
                                                   {"dds/", "runtime/cyclonedds/"}}};
  std::vector<Violation> out;
  for (const auto& v : kVendors) {
    if (!target.starts_with(v.prefix)) continue;
    const std::string backend = v.backend;
    if (!file.starts_with(backend) && !file.starts_with("tests/" + backend)) {
      out.push_back(
          {file, line, "<" + target + "> is a DDS vendor header: only " + backend + " sees it"});
    }
  }
  return out;
}

std::vector<Violation> check_tree(const fs::path& root, const std::vector<std::string>& files) {
  std::vector<Violation> out;
  for (const auto& file : files) {
    std::ifstream in(root / file);
    std::string text;
    int line = 0;
    while (std::getline(in, text)) {
      ++line;
      const auto inc = parse_include(text);
      if (!inc) continue;
      const auto found = inc->quoted ? check_include(file, line, inc->target, root)
                                     : check_system_include(file, line, inc->target);
      out.insert(out.end(), found.begin(), found.end());
    }
  }
  return out;
}

}  // namespace swarmrl::architecture
