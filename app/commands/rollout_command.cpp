// `swarmrl rollout`: runs N episodes of a policy and writes the episode log of
// docs/environment.md (JSON Lines) to --log (`-`: stdout).
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "app/commands.h"
#include "app/config_options.h"
#include "app/episode_options.h"
#include "app/policy_factory.h"
#include "env/episode_log.h"

namespace swarmrl::cli {

Command add_rollout_command(CLI::App& parent) {
  auto options = std::make_shared<EpisodeOptions>();
  options->policy = "random";
  options->episodes = 1;
  Command command = make_command(parent, "rollout", "Run episodes of a policy and write the episode log (JSON Lines)");
  CLI::App& app = *command.app;
  add_episode_options(app, *options, "Episodes to run", /*log_required=*/true,
                      "Episode log to write (JSON Lines; - for stdout)");
  command.run = [options] {
    const pb::Config config = resolve_config(options->config);
    const env::Scenario scenario = env::Scenario::from_config(config.env());
    auto policy = make_policy(options->policy, config, options->seed, options->deterministic);
    EpisodeLogFile log(options->log, options->log_obs);
    env::run_episodes(scenario, *policy, options->episodes, options->seed, {&log.writer()});
    log.finish();
    return 0;
  };
  return command;
}

}  // namespace swarmrl::cli
