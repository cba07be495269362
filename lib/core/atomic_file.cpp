#include "core/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <mutex>
#include <sys/stat.h>
#include <unistd.h>

namespace vitrail {
namespace {

// Temporary files alive right now, for the signal handler.  Fixed-size slots of plain
// chars, because a signal handler may only touch async-signal-safe state.
constexpr int max_live = 64;
constexpr int max_path = 4096;
char live_paths[max_live][max_path];
std::atomic<bool> live_used[max_live];
std::mutex live_mutex;

int register_live(const std::string& path) {
  if (path.size() >= max_path) return -1;
  std::lock_guard<std::mutex> lock(live_mutex);
  for (int k = 0; k < max_live; ++k)
    if (!live_used[k].load()) {
      std::memcpy(live_paths[k], path.c_str(), path.size() + 1);
      live_used[k].store(true);
      return k;
    }
  return -1;
}

void unregister_live(const std::string& path) {
  std::lock_guard<std::mutex> lock(live_mutex);
  for (int k = 0; k < max_live; ++k)
    if (live_used[k].load() && path == live_paths[k]) live_used[k].store(false);
}

extern "C" void cleanup_and_reraise(int sig) {
  for (int k = 0; k < max_live; ++k)
    if (live_used[k].load()) ::unlink(live_paths[k]);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string name_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::atomic<unsigned> temp_counter{0};

} // namespace

AtomicFile::AtomicFile(std::string final_path, const std::string& suffix) : final_(std::move(final_path)) {
  // Hidden, unique per process and per file, in the same folder (rename stays atomic).
  temp_ = folder_of(final_) + "/." + name_of(final_) + ".vitrail-" + std::to_string(::getpid()) +
          "-" + std::to_string(temp_counter.fetch_add(1)) + suffix;
  register_live(temp_);
}

AtomicFile::~AtomicFile() {
  if (!committed_) ::unlink(temp_.c_str());
  unregister_live(temp_);
}

Status AtomicFile::commit() {
  const int fd = ::open(temp_.c_str(), O_RDONLY);
  if (fd < 0) return Error::output(final_, std::string("temporary file vanished: ") + std::strerror(errno));
  const bool synced = ::fsync(fd) == 0;
  const int sync_errno = errno;
  ::close(fd);
  if (!synced)
    return Error::output(final_, std::string("cannot flush to disk: ") + std::strerror(sync_errno));
  if (::rename(temp_.c_str(), final_.c_str()) != 0)
    return Error::output(final_, std::string("cannot rename into place: ") + std::strerror(errno));
  committed_ = true;
  return {};
}

Status check_destination(const std::string& path) {
  if (path.empty()) return Error::usage("-o", "the output path is empty");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    return Error::output(path, "is a folder, not a file");
  const std::string folder = folder_of(path);
  if (::stat(folder.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    return Error::output(path, "folder '" + folder + "' does not exist");
  if (::access(folder.c_str(), W_OK) != 0)
    return Error::output(path, "folder '" + folder + "' is not writable");
  return {};
}

void install_interrupt_cleanup() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, cleanup_and_reraise);
}

} // namespace vitrail
