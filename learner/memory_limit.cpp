#include "learner/memory_limit.h"

#include <fstream>
#include <sstream>

namespace swarmrl::learner {
namespace {

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::optional<std::int64_t> number_of(const std::string& text) {
  std::istringstream in(text);
  long long v = 0;
  if (!(in >> v) || v < 0) return std::nullopt;
  return v;
}

// Room under a cgroup's limit: limit minus usage, both files of one cgroup.
std::optional<MemoryLimit> cgroup_room(const std::string& limit_path,
                                       const std::string& usage_path) {
  const auto limit_text = read_file(limit_path);
  if (!limit_text) return std::nullopt;
  const auto limit = cgroup_limit(*limit_text);
  if (!limit) return std::nullopt;
  const auto usage_text = read_file(usage_path);
  const std::int64_t usage = usage_text ? number_of(*usage_text).value_or(0) : 0;
  return MemoryLimit{*limit > usage ? *limit - usage : 0,
                     "cgroup limit " + limit_path + " minus its usage " + usage_path};
}

}  // namespace

std::optional<std::int64_t> meminfo_available(const std::string& meminfo) {
  std::istringstream lines(meminfo);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("MemAvailable:", 0) != 0) continue;
    const auto kb = number_of(line.substr(13));
    if (!kb) return std::nullopt;
    return *kb * 1024;
  }
  return std::nullopt;
}

std::optional<std::int64_t> cgroup_limit(const std::string& text) {
  if (text.rfind("max", 0) == 0) return std::nullopt;
  const auto v = number_of(text);
  if (!v || *v >= (std::int64_t{1} << 62)) return std::nullopt;
  return v;
}

std::optional<MemoryLimit> available_memory() {
  std::optional<MemoryLimit> best;
  const auto consider = [&best](std::optional<MemoryLimit> candidate) {
    if (candidate && (!best || candidate->bytes < best->bytes)) best = std::move(candidate);
  };
  if (const auto meminfo = read_file("/proc/meminfo")) {
    if (const auto bytes = meminfo_available(*meminfo))
      consider(MemoryLimit{*bytes, "MemAvailable in /proc/meminfo"});
  }
  consider(cgroup_room("/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory.current"));  // v2
  consider(cgroup_room("/sys/fs/cgroup/memory/memory.limit_in_bytes",
                       "/sys/fs/cgroup/memory/memory.usage_in_bytes"));  // v1
  return best;
}

}  // namespace swarmrl::learner
