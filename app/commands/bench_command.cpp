// `swarmrl bench <area>`: a group of benchmarks, one subcommand per area.
// Each area adds its own with an add_bench_<area>_command() (commands.h).
#include <memory>
#include <vector>

#include "app/commands.h"

namespace swarmrl::cli {

Command add_bench_command(CLI::App& parent) {
  Command command;
  command.app = parent.add_subcommand("bench", "Benchmarks (prints NAME: VALUE lines, the headline figure last)");
  command.app->require_subcommand(1);
  auto areas = std::make_shared<std::vector<Command>>();
  areas->push_back(add_bench_env_command(*command.app));
  areas->push_back(add_bench_transport_command(*command.app));
  areas->push_back(add_bench_learner_command(*command.app));
  areas->push_back(add_bench_mission_command(*command.app));
  command.run = [areas] {
    for (const auto& area : *areas) {
      if (area.app->parsed()) return area.run();
    }
    return 2;
  };
  return command;
}

}  // namespace swarmrl::cli
