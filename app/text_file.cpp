#include "app/text_file.h"

#include <fstream>
#include <stdexcept>

namespace swarmrl::cli {

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

}  // namespace swarmrl::cli
