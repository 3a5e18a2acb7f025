#include "runtime/training/distributed_train.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "runtime/process/supervisor.h"

namespace swarmrl::process {

std::string self_executable() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return "/proc/self/exe";
  std::string path(buf, static_cast<std::size_t>(n));
  // Rebuilt or removed while running: the path names another file or none,
  // but the running binary stays reachable (and consistent with the children
  // already started) through /proc/self/exe.
  if (path.ends_with(" (deleted)")) return "/proc/self/exe";
  return path;
}

int run_distributed_training(const DistributedTrainRequest& r, const std::atomic<bool>& stop) {
  if (r.actors < 1 || r.actors > 256) {
    throw std::invalid_argument("--actors " + std::to_string(r.actors) + ": expected 1 to 256");
  }
  std::vector<std::string> common{"--config", r.config_path, "--run", r.run};
  common.insert(common.end(), r.transport_args.begin(), r.transport_args.end());

  Supervisor supervisor(self_executable());
  ChildSpec learner{"learner", {"learner"}, false};
  learner.args.insert(learner.args.end(), common.begin(), common.end());
  learner.args.insert(learner.args.end(), {"--runs-dir", r.runs_dir});
  if (r.resume) learner.args.push_back("--resume");
  const std::size_t learner_index = supervisor.add(learner);
  for (int k = 0; k < r.actors; ++k) {
    ChildSpec actor{"actor " + std::to_string(k), {"actor"}, true};
    actor.args.insert(actor.args.end(), common.begin(), common.end());
    if (!r.actor_vendor.empty()) {  // replaces the learner's --transport, if any
      auto it = std::find(actor.args.begin(), actor.args.end(), "--transport");
      if (it != actor.args.end()) actor.args.erase(it, it + 2);
      actor.args.insert(actor.args.end(), {"--transport", r.actor_vendor});
    }
    actor.args.insert(actor.args.end(), {"--actor-id", std::to_string(k)});
    supervisor.add(actor);
  }
  std::fprintf(stderr, "swarmrl train: learner pid %d, %d actor(s), run '%s'\n",
               supervisor.pid(learner_index), r.actors, r.run.c_str());
  return supervisor.run(learner_index, stop);
}

}  // namespace swarmrl::process
