#pragma once

#include <string>

namespace swarmrl::cli {

// "swarmrl 0.1.0 (DDS: fastdds 2.9.1, cyclonedds 0.10.2)"
std::string version_text();

}  // namespace swarmrl::cli
