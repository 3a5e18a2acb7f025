// Starting the `swarmrl uav` processes of a fielded mission: what `swarmrl
// mission --launch` and `swarmrl bench mission` both do.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/config_options.h"
#include "app/transport_flags.h"
#include "runtime/process/supervisor.h"

namespace swarmrl::cli {

// What every UAV of the mission is started with: the mission's config and
// overrides (the same resolved config, so the same config hash), the
// checkpoint it flies and the transport flags.
struct UavLaunch {
  ConfigOptions config;
  std::string mission;
  std::string checkpoint;  // or
  std::string follow;      // a training run whose weights the UAVs fly
  std::string run_config;  // with follow: that run's config file (empty: config's)
  std::uint64_t seed = 0;
  bool deterministic = false;
  TransportFlagValues transport;
};

// argv of `swarmrl uav` for UAV `id`.
std::vector<std::string> uav_args(const UavLaunch& launch, int id);

// Starts UAVs 0..num_uavs-1 under `uavs`; returns each one's child index.
std::vector<std::size_t> launch_uavs(const UavLaunch& launch, int num_uavs,
                                     process::Supervisor& uavs);

}  // namespace swarmrl::cli
