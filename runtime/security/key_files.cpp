#include "runtime/security/internal/key_files.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "runtime/security/security_error.h"

namespace swarmrl::security::files {

namespace fs = std::filesystem;

void write_new_file(const fs::path& path, const std::string& content, mode_t mode) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
  if (fd < 0) {
    throw SecurityError("security: " + path.string() + ": cannot create (" + std::strerror(errno) +
                        ")");
  }
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      throw SecurityError("security: " + path.string() + ": write failed (" + std::strerror(errno) +
                          ")");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    throw SecurityError("security: " + path.string() + ": write failed (" + std::strerror(errno) +
                        ")");
  }
}

void replace_file(const fs::path& path, const std::string& content) {
  const fs::path tmp = path.string() + ".tmp";
  fs::remove(tmp);
  write_new_file(tmp, content, 0644);
  fs::rename(tmp, path);
}

void make_dir(const fs::path& path, fs::perms perms) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec)
    throw SecurityError("security: " + path.string() + ": cannot create directory (" +
                        ec.message() + ")");
  fs::permissions(path, perms, ec);
}

}  // namespace swarmrl::security::files
