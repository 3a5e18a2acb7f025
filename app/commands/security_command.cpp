// `swarmrl security init` and `security add-actor`: the DDS-Security
// directory of one swarm (runtime/security/security_dir.h, docs/security.md).
#include <algorithm>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "runtime/security/security_dir.h"

namespace swarmrl::cli {

namespace {

void print_report(const std::string& dir, const security::InitReport& report) {
  std::cout << "security directory " << dir << "\n";
  for (const auto& name : report.created) std::cout << "  created " << name << "\n";
  for (const auto& name : report.kept)
    std::cout << "  kept    " << name << " (already there, untouched)\n";
  // One line per host (in --hosts order): the bundle to copy there and who runs on it.
  std::vector<std::string> hosts;
  for (const auto& p : report.placement)
    if (std::find(hosts.begin(), hosts.end(), p.host) == hosts.end()) hosts.push_back(p.host);
  for (const auto& host : hosts) {
    std::cout << "  host " << host << ": copy " << dir << "/hosts/" << host << "/ (";
    const char* sep = "";
    for (const auto& p : report.placement) {
      if (p.host != host) continue;
      std::cout << sep << p.identity;
      sep = " ";
    }
    std::cout << ")\n";
  }
  std::cout << "Deploy DIR/ca/ nowhere: it holds the CA keys. Each process needs identity_ca.pem, "
               "permissions_ca.pem, governance.p7s and its own DIR/<identity>/.\n";
}

}  // namespace

Command add_security_command(CLI::App& parent) {
  Command command = make_command(parent, "security", "DDS-Security keys and documents of a swarm");
  CLI::App& app = *command.app;
  app.require_subcommand(1);

  struct InitArgs {
    security::InitOptions options;
    std::string protection = "data";
  };
  auto init = std::make_shared<InitArgs>();
  CLI::App* init_app = app.add_subcommand(
      "init",
      "Make (or complete) a swarm's security directory: CAs, learner, monitor, actor-0..N-1, "
      "mission, uav-0..N-1");
  init_app->add_option("--dir", init->options.dir, "Security directory (created if missing)")
      ->required();
  init_app->add_option("--actors", init->options.actors, "Actor identities actor-0 .. actor-(N-1)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  init_app
      ->add_option("--uavs", init->options.uavs,
                   "Fielded missions: identities mission and uav-0 .. uav-(N-1) (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0, 64));
  init_app
      ->add_option("--run", init->options.partition,
                   "Runs (DDS partitions) the permissions allow; a pattern, * for any")
      ->capture_default_str();
  init_app
      ->add_option("--protection", init->protection,
                   "data: weights and trajectories encrypted, discovery and liveliness protected; "
                   "full: every RTPS message encrypted too")
      ->capture_default_str()
      ->check(CLI::IsMember({"data", "full"}));
  init_app->add_option(
      "--hosts", init->options.hosts,
      "H1,H2,...: learner, monitor and mission on H1, actor-K and uav-K on the hosts "
      "after it round-robin; one bundle per host in DIR/hosts/<H>/ (its identities' keys only)");
  init_app
      ->add_option("--days", init->options.valid_days,
                   "Validity of the certificates and permissions")
      ->capture_default_str()
      ->check(CLI::Range(1, 36500));

  auto add_dir = std::make_shared<std::string>();
  CLI::App* add_app = app.add_subcommand(
      "add-actor", "Add one more actor identity to a swarm's security directory");
  add_app->add_option("--dir", *add_dir, "Security directory made by security init")->required();

  command.run = [init, init_app, add_app, add_dir] {
    if (init_app->parsed()) {
      init->options.protection = security::parse_protection(init->protection);
      print_report(init->options.dir, security::init_security_dir(init->options));
      return 0;
    }
    if (add_app->parsed()) {
      std::cout << "added " << security::add_actor(*add_dir) << " to " << *add_dir << "\n";
      return 0;
    }
    return 2;
  };
  return command;
}

}  // namespace swarmrl::cli
