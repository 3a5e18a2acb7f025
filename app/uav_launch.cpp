#include "app/uav_launch.h"

namespace swarmrl::cli {

std::vector<std::string> uav_args(const UavLaunch& launch, int id) {
  std::vector<std::string> args{"uav",          "--id",   std::to_string(id),         "--mission",
                                launch.mission, "--seed", std::to_string(launch.seed)};
  if (launch.follow.empty()) {
    args.insert(args.end(), {"--checkpoint", launch.checkpoint});
  } else {
    args.insert(args.end(), {"--follow", launch.follow});
    if (!launch.run_config.empty()) args.insert(args.end(), {"--run-config", launch.run_config});
  }
  if (!launch.config.config_path.empty())
    args.insert(args.end(), {"--config", launch.config.config_path});
  for (const auto& s : launch.config.overrides) args.insert(args.end(), {"--set", s});
  if (launch.deterministic) args.push_back("--deterministic");
  const auto flags = transport_flag_args(launch.transport);
  args.insert(args.end(), flags.begin(), flags.end());
  return args;
}

std::vector<std::size_t> launch_uavs(const UavLaunch& launch, int num_uavs,
                                     process::Supervisor& uavs) {
  std::vector<std::size_t> index;
  for (int i = 0; i < num_uavs; ++i)
    index.push_back(uavs.add({"uav " + std::to_string(i), uav_args(launch, i), false}));
  return index;
}

}  // namespace swarmrl::cli
