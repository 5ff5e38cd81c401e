#include "ergolift/scenario/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <sys/stat.h>
#include <unistd.h>

namespace ergolift {

bool write_file_atomically(const std::string& path, std::string_view text, std::string& error) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (target.filename().empty()) {
    error = path + ": not a file name";
    return false;
  }
  // A unique temporary beside the target, so that two writers never share one and the
  // rename stays within one file system.
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string temporary = (folder / ("." + target.filename().string() + ".partial.XXXXXX")).string();
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) {
    error = path + ": cannot write: " + std::strerror(errno);
    return false;
  }
  bool ok = true;
  std::size_t done = 0;
  while (ok && done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) ok = false;
    else done += static_cast<std::size_t>(n);
  }
  int saved = errno;
  if (ok && ::fchmod(fd, 0644) != 0) { ok = false; saved = errno; }
  if (::close(fd) != 0 && ok) { ok = false; saved = errno; }
  if (ok && std::rename(temporary.c_str(), path.c_str()) != 0) { ok = false; saved = errno; }
  if (!ok) {
    std::remove(temporary.c_str());
    error = path + ": cannot write: " + std::strerror(saved);
  }
  return ok;
}

}  // namespace ergolift
