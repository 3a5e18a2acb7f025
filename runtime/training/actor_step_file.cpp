#include "runtime/training/actor_step_file.h"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>

#include "learner/append_file.h"

namespace swarmrl::process {

ActorStepFile::ActorStepFile(const std::string& dir, int actor_id, std::uint64_t incarnation) {
  if (dir.empty()) return;
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw std::invalid_argument("--step-counts '" + dir + "': expected a writable directory");
  }
  char name[64];
  std::snprintf(name, sizeof name, "/actor-%d-%016llx.steps", actor_id,
                static_cast<unsigned long long>(incarnation));
  path_ = dir + name;
  char prefix[64];
  std::snprintf(prefix, sizeof prefix, "%016llx %d ", static_cast<unsigned long long>(incarnation),
                actor_id);
  line_prefix_ = prefix;
  write({});
}

void ActorStepFile::write(const ActorStepCounts& c) {
  if (path_.empty()) return;
  // incarnation actor_id sampled published abandoned
  char counts[80];
  std::snprintf(counts, sizeof counts, "%lld %lld %lld\n", static_cast<long long>(c.sampled),
                static_cast<long long>(c.published), static_cast<long long>(c.abandoned));
  std::string error;
  const bool ok = learner::replace_whole(path_, line_prefix_ + counts, error);
  if (!ok && !failing_) {
    std::fprintf(stderr, "swarmrl actor: step counts not written (%s); retrying each fragment\n",
                 error.c_str());
  }
  failing_ = !ok;
}

}  // namespace swarmrl::process
