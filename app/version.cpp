#include "app/version.h"

namespace swarmrl::cli {

std::string version_text() {
  std::string text = "swarmrl " SWARMRL_VERSION " (DDS vendors:";
  const char* sep = " ";
#ifdef SWARMRL_HAVE_FASTDDS
  text += sep;
  text += "fastdds " SWARMRL_FASTDDS_VERSION;
  sep = ", ";
#endif
#ifdef SWARMRL_HAVE_CYCLONEDDS
  text += sep;
  text += "cyclonedds " SWARMRL_CYCLONEDDS_VERSION;
  sep = ", ";
#endif
  if (sep[0] == ' ') text += " none";
  return text + ")";
}

}  // namespace swarmrl::cli
