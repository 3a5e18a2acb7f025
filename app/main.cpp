// The `swarmrl` command line. Parse errors (unknown subcommand or flag, bad
// value) exit with code 2; errors that end a command print one message and
// exit nonzero; nothing here crashes on bad input.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <vector>

#include "app/commands.h"
#include "app/version.h"
#include "runtime/process/memory_policy.h"

int main(int argc, char** argv) {
  swarmrl::process::return_large_blocks_when_freed();
  using namespace swarmrl::cli;
  CLI::App app{"swarmrl: multi-agent PPO for a condition-aware UAV swarm, over DDS"};
  app.require_subcommand(1);
  app.set_version_flag("--version", version_text());

  // In the order --help lists them.
  std::vector<Command> commands;
  for (auto* add :
       {add_version_command, add_learner_command, add_actor_command, add_monitor_command,
        add_train_command, add_rollout_command, add_eval_command, add_render_command,
        add_replay_command, add_mission_command, add_uav_command, add_report_command,
        add_bench_command, add_security_command, add_flood_command}) {
    commands.push_back(add(app));
  }

  // CLI11 says only "A subcommand is required" for a misspelt one: name it.
  const auto is_subcommand = [&app](const std::string& name) {
    for (const auto* sub : app.get_subcommands({})) {
      if (sub->get_name() == name) return true;
    }
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !is_subcommand(argv[1])) {
    std::cerr << "swarmrl: unknown subcommand '" << argv[1] << "'; expected one of:";
    for (const auto* sub : app.get_subcommands({})) std::cerr << " " << sub->get_name();
    std::cerr << "\nRun with --help for more information.\n";
    return 2;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }

  for (const auto& command : commands) {
    if (command.app->parsed()) {
      try {
        return command.run();
      } catch (const std::exception& e) {
        std::cerr << "swarmrl " << command.app->get_name() << ": error: " << e.what() << "\n";
        return 1;
      }
    }
  }
  // bench has its own subcommands; reached only if a parent without a runner parsed.
  std::cerr << app.help() << "\n";
  return 2;
}
