// `swarmrl monitor`: a separate DDS participant that shows live either a
// training run (--run: the alive actors, steps/s, policy lag, the learner's
// iteration, reward and coverage) or a fielded mission (--mission: its grid,
// docs/missions.md "Watching"). --once prints one snapshot after --duration
// seconds of listening.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <iostream>
#include <memory>
#include <thread>

#include "app/commands.h"
#include "app/config_options.h"
#include "app/transport_flags.h"
#include "runtime/monitor/mission_view.h"
#include "runtime/monitor/monitor_view.h"
#include "runtime/process/stop_signals.h"

namespace swarmrl::cli {

namespace {

struct MonitorOptions : RunOptions {
  std::string mission;
  bool once = false;
  double duration_s = 0;
  double interval_s = 1;
};

// Every 50 ms `drain` takes what arrived; a frame every --interval (unless
// --once) and one at the end. `clear`: each frame replaces the previous one.
void watch(const MonitorOptions& o, const std::atomic<bool>& stop,
           const std::function<void()>& drain, const std::function<std::string()>& render,
           bool clear) {
  using Clock = std::chrono::steady_clock;
  using namespace std::chrono_literals;
  const auto print = [&] { std::cout << (clear ? "\033[H\033[2J" : "") << render(); };
  const double duration = o.once && o.duration_s <= 0 ? 3.0 : o.duration_s;
  const auto start = Clock::now();
  auto last_draw = start;
  while (!stop) {
    drain();
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (duration > 0 && elapsed >= duration) break;
    if (!o.once &&
        std::chrono::duration<double>(Clock::now() - last_draw).count() >= o.interval_s) {
      print();
      std::cout << std::endl;
      last_draw = Clock::now();
    }
    std::this_thread::sleep_for(50ms);
  }
  print();
  std::cout << std::flush;
}

int watch_run(const MonitorOptions& o, const std::atomic<bool>& stop) {
  using namespace std::chrono_literals;
  const pb::Config config = resolve_config(o.config);
  auto transport =
      transport::make_transport(run_transport(config, o, "swarmrl monitor", "monitor"));
  auto statuses = transport->make_actor_status_reader();
  auto progress = transport->make_progress_reader();
  process::MonitorView view(o.run);
  const auto drain = [&] {
    transport::ActorStatus s;
    while (statuses->take(s, 0ms)) view.on_status(s);
    for (const int id : statuses->take_lost_actors()) view.on_lost(id);
    transport::TrainingProgress p;
    while (progress->take(p, 0ms)) view.on_progress(p);
  };
  const auto render = [&] { return view.render(); };
  watch(o, stop, drain, render, /*clear=*/false);
  return 0;
}

// The mission's partition is its name: the run of the transport options, as
// for `swarmrl uav`.
int watch_mission(const MonitorOptions& o, const std::atomic<bool>& stop) {
  using namespace std::chrono_literals;
  const pb::Config config = resolve_config(o.config);
  RunOptions as_run = o;
  as_run.run = o.mission;
  auto transport =
      transport::make_transport(run_transport(config, as_run, "swarmrl monitor", "monitor"));
  auto states = transport->make_mission_state_reader();
  process::MissionView view(o.mission);
  transport::MissionState state;  // reused: its arrays keep their capacity
  const auto drain = [&] {
    while (states->take(state, 0ms)) view.on_state(state);
  };
  // Redrawing in place reads as a live picture; a pipe or file gets every frame.
  const auto render = [&] { return view.render(); };
  watch(o, stop, drain, render, /*clear=*/::isatty(STDOUT_FILENO) == 1);
  return 0;
}

}  // namespace

Command add_monitor_command(CLI::App& parent) {
  auto o = std::make_shared<MonitorOptions>();
  Command command =
      make_command(parent, "monitor", "Watch a distributed run or a fielded mission live over DDS");
  CLI::App& app = *command.app;
  add_config_options(app, o->config, /*required=*/false);
  CLI::Option* run = app.add_option("--run", o->run, "Run name (the DDS partition) to watch");
  CLI::Option* mission = app.add_option(
      "--mission", o->mission, "Fielded mission (its name, the DDS partition) to draw the grid of");
  run->excludes(mission);  // CLI11 makes it mutual
  // One of the two: a parse error (exit 2) as for any missing option.
  app.callback([run, mission] {
    if (run->count() == 0 && mission->count() == 0) throw CLI::RequiredError("--run or --mission");
  });
  add_transport_flags(app, o->transport);
  app.add_flag("--once", o->once,
               "Print one snapshot after listening --duration seconds (default 3) and exit");
  app.add_option("--duration", o->duration_s, "Stop after SEC seconds (0: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--interval", o->interval_s, "Seconds between redraws")
      ->check(CLI::PositiveNumber);
  command.run = [o] {
    process::StopSignals signals;  // before any DDS thread exists
    return o->mission.empty() ? watch_run(*o, signals.flag()) : watch_mission(*o, signals.flag());
  };
  return command;
}

}  // namespace swarmrl::cli
