// The memory this process may still use: MemAvailable of /proc/meminfo, or
// the room left under this process's cgroup limit (v2 memory.max or v1
// memory.limit_in_bytes, minus what the cgroup uses) where that is lower.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace swarmrl::learner {

struct MemoryLimit {
  std::int64_t bytes = 0;
  std::string source;  // where `bytes` came from, for messages
};

// MemAvailable of a /proc/meminfo text, in bytes; nullopt if absent.
std::optional<std::int64_t> meminfo_available(const std::string& meminfo);
// A cgroup limit file's value in bytes; nullopt for "max" or the v1
// "unlimited" value (at least 2^62), or text that is no number.
std::optional<std::int64_t> cgroup_limit(const std::string& text);

// Reads /proc/meminfo and the cgroup files; nullopt if none can be read.
std::optional<MemoryLimit> available_memory();

}  // namespace swarmrl::learner
