#include "core/atomic_file.hpp"

#include <filesystem>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <mutex>
#include <sys/stat.h>
#include <unistd.h>

namespace vitrail {
namespace {

// Temporary files alive right now, for the signal handler.  Fixed-size slots of plain
// chars, because a signal handler may only touch async-signal-safe state.  Enough for every
// writer at once: --jobs is at most 256, and each job holds at most a few temporary files.
constexpr int max_live = 1024;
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

void unlink_live() {
  for (int k = 0; k < max_live; ++k)
    if (live_used[k].load()) ::unlink(live_paths[k]);
}

extern "C" void cleanup_and_reraise(int sig) {
  unlink_live();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

// A library that gives up by calling exit() (libjpeg's default error handler does) skips the
// destructors of the AtomicFiles on the stack: their temporary files go here.
extern "C" void cleanup_at_exit() { unlink_live(); }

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
  // Hidden, unique per process and per file, in the same folder (rename stays atomic).  The
  // name is shortened if need be: a temporary name over NAME_MAX (255) bytes would make a
  // valid output path fail.
  const std::string tail = ".vitrail-" + std::to_string(::getpid()) + "-" +
                           std::to_string(temp_counter.fetch_add(1)) + suffix;
  std::string name = name_of(final_);
  constexpr std::size_t name_max = 255;
  if (1 + name.size() + tail.size() > name_max) name.resize(name_max > 1 + tail.size() ? name_max - 1 - tail.size() : 0);
  temp_ = folder_of(final_) + "/." + name + tail;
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
  // Never rename over a device or a pipe (as root, '-o /dev/null' would replace the device node).
  struct stat st {};
  if (::stat(final_.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    return Error::output(final_, "is not a regular file: it is not replaced");
  if (::rename(temp_.c_str(), final_.c_str()) != 0)
    return Error::output(final_, std::string("cannot rename into place: ") + std::strerror(errno));
  committed_ = true;
  return {};
}

Status commit_all(PendingFiles& files) {
  for (auto& f : files) VT_TRY(f->commit());
  files.clear();
  return {};
}

Status check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  namespace fs = std::filesystem;
  auto key = [](const std::string& p) {
    std::error_code ec;
    const fs::path c = fs::weakly_canonical(fs::path(p), ec);
    return ec ? fs::path(p).lexically_normal().string() : c.string();
  };
  for (std::size_t i = 0; i < outputs.size(); ++i)
    for (std::size_t j = i + 1; j < outputs.size(); ++j) {
      if (outputs[i].second.empty() || outputs[j].second.empty()) continue;
      if (key(outputs[i].second) == key(outputs[j].second))
        return Error::usage(outputs[j].first, "names the same file as " + outputs[i].first + " ('" +
                                                  outputs[j].second + "'): one would replace the other");
    }
  return {};
}

Status make_output_folders(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(folder_of(path), ec);
  if (ec) return Error::output(path, "cannot create folder '" + folder_of(path) + "': " + ec.message());
  return {};
}

Status check_destination(const std::string& path, bool folders_may_be_made) {
  if (path.empty()) return Error::usage("-o", "the output path is empty");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) return Error::output(path, "is a folder, not a file");
    // Outputs replace the destination by a rename, which would replace a device node (as root,
    // '-o /dev/null' would leave a regular file in its place) or a named pipe.
    if (!S_ISREG(st.st_mode))
      return Error::output(path, "is not a regular file (a device, pipe or socket); write to standard output "
                                 "with '-o -' instead");
  }
  std::string folder = folder_of(path);
  if (::stat(folder.c_str(), &st) != 0) {
    if (errno == ENOTDIR) return Error::output(path, "folder '" + folder + "' is not a folder (part of it is a file)");
    if (!folders_may_be_made) return Error::output(path, "folder '" + folder + "' does not exist");
    // The folders will be made: what must exist, and be writable, is the nearest ancestor.
    while (::stat(folder.c_str(), &st) != 0) {
      if (errno == ENOTDIR) return Error::output(path, "folder '" + folder + "' is not a folder (part of it is a file)");
      const std::string up = folder_of(folder);
      if (up == folder) return Error::output(path, "folder '" + folder + "' does not exist");
      folder = up;
    }
  }
  if (!S_ISDIR(st.st_mode)) return Error::output(path, "folder '" + folder + "' is not a folder (it is a file)");
  if (::access(folder.c_str(), W_OK) != 0)
    return Error::output(path, "folder '" + folder + "' is not writable");
  return {};
}

void install_interrupt_cleanup() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    // A signal ignored by whoever started us (nohup, a background job) stays ignored.
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    std::signal(sig, cleanup_and_reraise);
  }
  static std::once_flag at_exit;
  std::call_once(at_exit, [] { std::atexit(cleanup_at_exit); });
}

TempFileCleanup::TempFileCleanup(std::string path) : path_(std::move(path)) { register_live(path_); }

TempFileCleanup::~TempFileCleanup() { unregister_live(path_); }

} // namespace vitrail
