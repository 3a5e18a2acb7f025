// `swarmrl mission`: a fielded mission (docs/missions.md). Steps the world,
// publishes the mission state, applies the commands of the `swarmrl uav`
// processes (started here with --launch, else elsewhere) and writes the
// episode log of `swarmrl rollout --log`.
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>

#include "app/commands.h"
#include "app/config_options.h"
#include "app/episode_options.h"
#include "app/transport_flags.h"
#include "app/uav_launch.h"
#include "env/scenario.h"
#include "runtime/training/distributed_train.h"
#include "runtime/mission/mission_process.h"
#include "runtime/process/stop_signals.h"
#include "runtime/process/supervisor.h"

namespace swarmrl::cli {

namespace {

struct MissionOptions {
  EpisodeOptions episodes;
  std::string mission = "mission";
  std::string checkpoint;
  std::string follow;
  std::string run_config;
  bool launch = false;
  std::string uav_vendor;
  int kill_uav = -1;
  int kill_at_step = 0;
  TransportFlagValues transport;
};

// The launched UAVs: the mission's config, checkpoint and seed, the same
// transport flags (or --uav-transport).
UavLaunch uav_launch(const MissionOptions& o) {
  UavLaunch launch{.config = o.episodes.config,
                   .mission = o.mission,
                   .checkpoint = o.checkpoint,
                   .follow = o.follow,
                   .run_config = o.run_config,
                   .seed = o.episodes.seed,
                   .deterministic = o.episodes.deterministic,
                   .transport = o.transport};
  if (!o.uav_vendor.empty()) launch.transport.vendor = o.uav_vendor;
  return launch;
}

int run_mission_command(const MissionOptions& o) {
  process::StopSignals signals;  // before any child or DDS thread exists
  const pb::Config config = resolve_config(o.episodes.config);
  const int num_uavs = config.env().num_uavs();
  if (o.launch && o.checkpoint.empty() && o.follow.empty()) {
    throw std::invalid_argument(
        "--launch needs the UAVs' policy: --checkpoint PATH or --follow RUN");
  }
  if (!o.launch && !(o.checkpoint.empty() && o.follow.empty()))
    throw std::invalid_argument("--checkpoint and --follow are for the UAVs --launch starts");
  if (o.kill_uav >= 0) {
    if (!o.launch)
      throw std::invalid_argument("--kill-uav needs --launch (the mission kills a UAV it started)");
    if (o.kill_uav >= num_uavs) {
      throw std::invalid_argument("--kill-uav " + std::to_string(o.kill_uav) +
                                  ": this mission has UAVs 0.." + std::to_string(num_uavs - 1));
    }
    if (o.kill_at_step < 1) throw std::invalid_argument("--kill-uav needs --at-step T (T >= 1)");
  }
  process::MissionSettings settings;
  settings.mission = o.mission;
  RunOptions run{.config = o.episodes.config, .run = o.mission, .transport = o.transport};
  // With DDS-Security: identity `mission` (checked before the log is opened);
  // the launched UAVs get --security too.
  settings.transport = run_transport(config, run, "swarmrl mission", "mission");
  std::optional<EpisodeLogFile> log;
  if (!o.episodes.log.empty()) log.emplace(o.episodes.log, o.episodes.log_obs);
  settings.episodes = o.episodes.episodes;
  settings.seed = o.episodes.seed;
  if (log) settings.sinks.push_back(&log->writer());

  process::Supervisor uavs(process::self_executable());
  std::vector<std::size_t> index;
  if (o.launch) {
    index = launch_uavs(uav_launch(o), num_uavs, uavs);
    std::fprintf(stderr, "swarmrl mission '%s': started %d UAV process(es)\n", o.mission.c_str(),
                 num_uavs);
  }
  bool killed = false;
  settings.before_step = [&](int episode, int step) {
    if (killed || o.kill_uav < 0 || episode != 0 || step != o.kill_at_step) return;
    std::fprintf(stderr, "swarmrl mission: killing UAV %d (pid %d) with SIGKILL before step %d\n",
                 o.kill_uav, uavs.pid(index[o.kill_uav]), step);
    uavs.kill(index[o.kill_uav]);
    killed = true;
  };
  const process::MissionReport report = process::run_mission(config, settings, signals.flag());
  uavs.stop_all();
  if (log) log->finish();
  std::fprintf(
      stderr,
      "swarmrl mission '%s': %zu UAV(s) lost, %llu deadline(s) missed, %llu command(s) dropped, "
      "%llu late\n",
      o.mission.c_str(), report.lost.size(), static_cast<unsigned long long>(report.missed),
      static_cast<unsigned long long>(report.dropped),
      static_cast<unsigned long long>(report.late));
  return report.exit_code;
}

}  // namespace

Command add_mission_command(CLI::App& parent) {
  auto o = std::make_shared<MissionOptions>();
  Command command = make_command(
      parent, "mission", "Fly a fielded mission: one `swarmrl uav` process per UAV over DDS");
  CLI::App& app = *command.app;
  add_episode_options(app, o->episodes, "Episodes to fly", /*log_required=*/false,
                      "Episode log to write (JSON Lines; - for stdout), as `swarmrl rollout --log`",
                      /*with_policy=*/false);
  app.add_option("--mission", o->mission, "Mission name: the DDS partition")->capture_default_str();
  auto* checkpoint =
      app.add_option("--checkpoint", o->checkpoint, "Checkpoint the launched UAVs fly")
          ->check(CLI::ExistingFile);
  auto* follow = app.add_option(
      "--follow", o->follow,
      "Instead of --checkpoint: the launched UAVs fly the newest weights of training run RUN");
  checkpoint->excludes(follow);
  app.add_option("--run-config", o->run_config,
                 "With --follow: the config RUN trains with (default: --config)")
      ->check(CLI::ExistingFile)
      ->needs(follow);
  app.add_flag("--launch", o->launch,
               "Start one `swarmrl uav` process per UAV (else wait for UAVs started elsewhere)");
  app.add_option("--uav-transport", o->uav_vendor,
                 "DDS vendor of the launched UAVs (default: the mission's)")
      ->check(CLI::IsMember({"fastdds", "cyclonedds"}));
  app.add_option("--kill-uav", o->kill_uav, "With --launch: SIGKILL this UAV's process ...")
      ->check(CLI::Range(0, env::kMaxUavs - 1));
  app.add_option("--at-step", o->kill_at_step, "... before step T of the first episode")
      ->check(CLI::Range(1, 1 << 30));
  add_transport_flags(app, o->transport);
  command.run = [o] { return run_mission_command(*o); };
  return command;
}

}  // namespace swarmrl::cli
