#include "core/quiet_stderr.hpp"

#include <cstdio>
#include <fcntl.h>
#include <mutex>
#include <unistd.h>

namespace vitrail {
namespace {

// Nested and concurrent scopes share one redirection: the first redirects, the last restores.
std::mutex mutex;
int depth = 0;
int saved_fd = -1;

} // namespace

std::FILE* user_stderr() {
  static std::FILE* f = [] {
    std::lock_guard<std::mutex> lock(mutex);
    // If a quiet scope is open right now, the saved descriptor is the real one.
    const int src = saved_fd >= 0 ? saved_fd : STDERR_FILENO;
    const int fd = ::fcntl(src, F_DUPFD_CLOEXEC, 3);
    std::FILE* out = fd >= 0 ? ::fdopen(fd, "w") : nullptr;
    if (!out) return stderr;
    std::setvbuf(out, nullptr, _IOLBF, 0);
    return out;
  }();
  return f;
}

QuietStderr::QuietStderr() {
  std::lock_guard<std::mutex> lock(mutex);
  if (depth++ > 0) return;
  std::fflush(stderr);
  const int null_fd = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null_fd < 0) return;
  saved_fd = ::fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 3);
  if (saved_fd >= 0) ::dup2(null_fd, STDERR_FILENO);
  ::close(null_fd);
}

QuietStderr::~QuietStderr() {
  std::lock_guard<std::mutex> lock(mutex);
  if (--depth > 0) return;
  if (saved_fd >= 0) {
    std::fflush(stderr);
    ::dup2(saved_fd, STDERR_FILENO);
    ::close(saved_fd);
    saved_fd = -1;
  }
}

} // namespace vitrail
