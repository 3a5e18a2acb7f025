// `swarmrl flood`: a rogue participant for chaos tests (runtime/chaos/flood.h,
// docs/commands.md): random samples on every topic of run --run (and of
// mission --mission), at --rate per topic, for --seconds; with --garbage-to,
// UDP datagrams of random bytes and broken RTPS to the domain's ports of
// those hosts. Prints what it sent; exit 0.
#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "app/config_options.h"
#include "app/transport_flags.h"
#include "runtime/chaos/flood.h"
#include "runtime/process/stop_signals.h"

namespace swarmrl::cli {

Command add_flood_command(CLI::App& parent) {
  struct Options : RunOptions {
    chaos::FloodSettings flood;
    std::string identity = "monitor";
  };
  auto o = std::make_shared<Options>();
  Command command = make_command(
      parent, "flood",
      "Chaos test: flood a run's topics with random, wrong samples (and RTPS garbage)");
  CLI::App& app = *command.app;
  add_run_options(app, *o, "Run name (the DDS partition) to flood", /*config_required=*/false);
  app.add_option("--mission", o->flood.mission,
                 "Also flood this fielded mission's state and its UAVs' partitions");
  add_ranged_option(app, "--mission-uavs", o->flood.mission_uavs,
                    "UAV partitions of --mission flooded", 1, 64);
  add_ranged_option(app, "--rate", o->flood.rate_hz, "Samples per second on each topic", 0.1,
                    100000.0);
  add_ranged_option(app, "--seconds", o->flood.seconds, "How long (0: until Ctrl-C)", 0.0, 1e7);
  add_ranged_option(app, "--max-elements", o->flood.max_elements,
                    "Longest array of a sample (elements)", std::size_t{0}, std::size_t{1} << 22);
  app.add_option("--seed", o->flood.seed, "Seed of the random samples")->capture_default_str();
  app.add_option("--garbage-to", o->flood.garbage_hosts,
                 "IPv4 host(s) to send UDP garbage to on the domain's RTPS ports");
  app.add_option("--identity", o->identity,
                 "With --security: the identity of that swarm directory to join as")
      ->capture_default_str();
  command.run = [o] {
    process::StopSignals signals;  // before any DDS thread exists
    const pb::Config config = resolve_config(o->config);
    o->flood.transport = run_transport(config, *o, "swarmrl flood", o->identity);
    const chaos::FloodCounts c = chaos::run_flood(o->flood, signals.flag());
    std::printf(
        "flood: %llu samples written (%llu with the run's own header, %llu refused by "
        "back-pressure), %llu garbage datagrams; the run's weights %s\n",
        static_cast<unsigned long long>(c.written), static_cast<unsigned long long>(c.mimicked),
        static_cast<unsigned long long>(c.write_failures),
        static_cast<unsigned long long>(c.datagrams),
        c.heard_run ? "were heard" : "were never heard");
    return 0;
  };
  return command;
}

}  // namespace swarmrl::cli
