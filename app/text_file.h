// Writing a whole text file (reports, figure data, configs) in one call.
#pragma once

#include <filesystem>
#include <string>

namespace swarmrl::cli {

// Replaces `path` with `text`; throws std::runtime_error naming the path if
// it cannot be written.
void write_file(const std::filesystem::path& path, const std::string& text);

}  // namespace swarmrl::cli
