// `swarmrl monitor`: a separate DDS participant that shows a run live: the
// alive actors (steps/s, policy lag) and the learner's iteration, reward and
// coverage. --once prints one snapshot after --duration seconds of listening.
#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

#include "app/commands.h"
#include "app/config_options.h"
#include "app/transport_flags.h"
#include "runtime/process/monitor_view.h"
#include "runtime/process/stop_signals.h"

namespace swarmrl::cli {

Command add_monitor_command(CLI::App& parent) {
  struct Options : RunOptions {
    bool once = false;
    double duration_s = 0;
    double interval_s = 1;
  };
  auto o = std::make_shared<Options>();
  Command command = make_command(parent, "monitor", "Watch a distributed run live over DDS");
  CLI::App& app = *command.app;
  add_run_options(app, *o, "Run name (the DDS partition)", /*config_required=*/false);
  app.add_flag("--once", o->once,
               "Print one snapshot after listening --duration seconds (default 3) and exit");
  app.add_option("--duration", o->duration_s, "Stop after SEC seconds (0: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--interval", o->interval_s, "Seconds between redraws")
      ->check(CLI::PositiveNumber);
  command.run = [o] {
    using Clock = std::chrono::steady_clock;
    using namespace std::chrono_literals;
    process::StopSignals signals;
    const pb::Config config = resolve_config(o->config);
    auto transport =
        transport::make_transport(run_transport(config, *o, "swarmrl monitor", "monitor"));
    auto statuses = transport->make_actor_status_reader();
    auto progress = transport->make_progress_reader();
    process::MonitorView view(o->run);
    const double duration = o->once && o->duration_s <= 0 ? 3.0 : o->duration_s;
    const auto start = Clock::now();
    auto last_draw = start;
    while (!signals.flag()) {
      transport::ActorStatus s;
      while (statuses->take(s, 0ms)) view.on_status(s);
      for (const int id : statuses->take_lost_actors()) view.on_lost(id);
      transport::TrainingProgress p;
      while (progress->take(p, 0ms)) view.on_progress(p);
      const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
      if (duration > 0 && elapsed >= duration) break;
      if (!o->once &&
          std::chrono::duration<double>(Clock::now() - last_draw).count() >= o->interval_s) {
        std::cout << view.render() << std::endl;
        last_draw = Clock::now();
      }
      std::this_thread::sleep_for(50ms);
    }
    std::cout << view.render() << std::flush;
    return 0;
  };
  return command;
}

}  // namespace swarmrl::cli
