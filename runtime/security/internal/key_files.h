// Writing the files of a security directory: keys never overwritten and
// private from their first byte, public files replaced atomically.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>

namespace swarmrl::security::files {

// Writes a file that must not exist yet (O_EXCL: an existing key is never
// overwritten, even by a concurrent run), with `mode` from the start.
void write_new_file(const std::filesystem::path& path, const std::string& content, mode_t mode);

// Public files (certificates, documents) may be replaced: written beside and
// renamed, so a reader never sees half a file.
void replace_file(const std::filesystem::path& path, const std::string& content);

// Creates `path` (and parents) and sets `perms`.
void make_dir(const std::filesystem::path& path, std::filesystem::perms perms);

}  // namespace swarmrl::security::files
