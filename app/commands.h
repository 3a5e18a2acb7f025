// Every subcommand of `swarmrl`, one file each.
#pragma once

#include "app/command.h"

namespace swarmrl::cli {

Command add_version_command(CLI::App& parent);
Command add_learner_command(CLI::App& parent);
Command add_actor_command(CLI::App& parent);
Command add_monitor_command(CLI::App& parent);
Command add_train_command(CLI::App& parent);
Command add_rollout_command(CLI::App& parent);
Command add_eval_command(CLI::App& parent);
Command add_render_command(CLI::App& parent);
Command add_replay_command(CLI::App& parent);
Command add_mission_command(CLI::App& parent);
Command add_uav_command(CLI::App& parent);
// `swarmrl bench`: a group; each area adds its subcommand to it (bench_command.cpp).
Command add_bench_command(CLI::App& parent);
Command add_bench_env_command(CLI::App& bench);
Command add_bench_transport_command(CLI::App& bench);
Command add_bench_learner_command(CLI::App& bench);
Command add_bench_mission_command(CLI::App& bench);
Command add_report_command(CLI::App& parent);
Command add_security_command(CLI::App& parent);
Command add_flood_command(CLI::App& parent);

}  // namespace swarmrl::cli
