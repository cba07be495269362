#include "core/atomic_file.hpp"

#include <algorithm>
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
#include <vector>

namespace vitrail {
namespace {

// Temporary files alive right now, for the signal handler.  Fixed-size slots of plain
// chars, because a signal handler may only touch async-signal-safe state.  Enough for every
// writer at once: --jobs is at most 256, and each job holds at most a few temporary files.
//
// An AtomicFile's temporary file lives alone in a private folder of its own.  The handler
// runs on one thread while a writer on another may be about to create the file (OIIO opens
// it when it starts writing): a file unlinked just before its writer's open came back, and an
// interrupted sequence left a hidden .tmp beside its frames, under load.  A folder once
// removed lets nothing be created in it, so the handler removes the file and then the folder,
// and again if a writer got its file in between.
constexpr int max_live = 1024;
constexpr int max_path = 4096;
char live_paths[max_live][max_path];
std::atomic<bool> live_in_folder[max_live]; // the file's folder is its own, removed with it
std::atomic<bool> live_used[max_live];
std::mutex live_mutex;

int register_live(const std::string& path, bool own_folder = false) {
  if (path.size() >= max_path) return -1;
  std::lock_guard<std::mutex> lock(live_mutex);
  for (int k = 0; k < max_live; ++k)
    if (!live_used[k].load()) {
      std::memcpy(live_paths[k], path.c_str(), path.size() + 1);
      live_in_folder[k].store(own_folder);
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

// Async-signal-safe: unlink, rmdir and plain memory only.
void remove_live(int k) {
  ::unlink(live_paths[k]);
  if (!live_in_folder[k].load()) return;
  char folder[max_path];
  std::size_t slash = 0;
  for (std::size_t i = 0; i < max_path && live_paths[k][i]; ++i)
    if (live_paths[k][i] == '/') slash = i;
  if (slash == 0) return;
  std::memcpy(folder, live_paths[k], slash);
  folder[slash] = 0;
  // ENOTEMPTY: a writer created the file after the unlink; it cannot once the folder is gone.
  for (int attempt = 0; attempt < 100; ++attempt) {
    if (::rmdir(folder) == 0 || errno != ENOTEMPTY) return;
    ::unlink(live_paths[k]);
  }
}

// A temporary folder is registered before it is made, so a signal that comes once it exists
// finds it.  A thread making one while the handler runs on another is the last gap: `dying`
// and `making` close it (each side writes its flag, then reads the other's; sequentially
// consistent atomics): a maker that saw no signal is waited for, one that came later stops.
std::atomic<bool> dying{false};
std::atomic<int> making{0};

void unlink_live() {
  dying.store(true);
  // Bounded: the handler may be running on the maker's own thread, which cannot finish.
  for (int spin = 0; spin < 2000 && making.load() > 0; ++spin) {
    const timespec pause{0, 100000}; // 0.1 ms; nanosleep is async-signal-safe
    ::nanosleep(&pause, nullptr);
  }
  for (int k = 0; k < max_live; ++k)
    if (live_used[k].load()) remove_live(k);
}

// Makes `folder`, registered first as `temp`'s (errno set when it fails), unless the process
// is being ended by a signal, in which case the thread waits for that end.
bool make_live_folder(const std::string& temp, const std::string& folder) {
  making.fetch_add(1);
  if (dying.load()) {
    making.fetch_sub(1);
    for (;;) ::pause(); // the handler is removing what exists; the process ends with it
  }
  register_live(temp, true);
  const bool made = ::mkdir(folder.c_str(), 0700) == 0;
  const int e = errno;
  making.fetch_sub(1);
  if (!made) unregister_live(temp);
  errno = e;
  return made;
}

// A line for the person who pressed Ctrl-C (set_interrupt_hint), written with write(2) to
// the descriptor of vitrail's own messages: both are async-signal-safe.
char hint_text[1024];
std::atomic<int> hint_length{0};
std::atomic<int> hint_fd{-1};

extern "C" void cleanup_and_reraise(int sig) {
  unlink_live();
  const int n = hint_length.load();
  const int fd = hint_fd.load();
  if (n > 0 && fd >= 0) {
    ssize_t ignored = ::write(fd, hint_text, static_cast<std::size_t>(n));
    (void)ignored;
  }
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

std::atomic<unsigned> temp_counter{0};

} // namespace

std::string temp_folder() {
  const char* base = std::getenv("TMPDIR");
  return base && *base ? base : "/tmp";
}

int make_temp_file(const std::string& stem, const std::string& suffix, std::string& path) {
  const std::string tmpl = temp_folder() + "/vitrail-" + stem + "-XXXXXX" + suffix;
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back(0);
  const int fd = ::mkstemps(name.data(), static_cast<int>(suffix.size()));
  if (fd >= 0) path = name.data();
  return fd;
}

int write_all(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  std::size_t done = 0;
  while (done < n) {
    const ssize_t w = ::write(fd, p + done, n - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return w < 0 ? errno : EIO;
    done += static_cast<std::size_t>(w);
  }
  return 0;
}

std::string link_target(const std::string& path) {
  std::string p = path;
  for (int hops = 0; hops < 40; ++hops) { // the kernel's own limit on a chain of links
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    std::vector<char> buf(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : 255) + 2);
    const ssize_t n = ::readlink(p.c_str(), buf.data(), buf.size() - 1);
    if (n <= 0) return p;
    std::string to(buf.data(), static_cast<std::size_t>(n));
    // A magic link of /proc (fd 1 on a pipe: 'pipe:[123]') names no file; only streams use
    // those, and they are opened by the name given.
    if (to.empty() || (to[0] != '/' && to.find(":[") != std::string::npos)) return p;
    p = to[0] == '/' ? to : folder_of(p) + "/" + to;
  }
  return p;
}

bool is_stream_destination(const std::string& path) {
  if (path == "-") return true;
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode));
}

AtomicFile::AtomicFile(std::string final_path, const std::string& suffix) : final_(std::move(final_path)) {
  stream_ = is_stream_destination(final_);
  if (stream_) {
    // A stream gets the whole file at once: the writers (OIIO, OpenCV) want a seekable path.
    target_ = final_ == "-" ? "standard output" : final_;
  } else {
    target_ = link_target(final_);
  }
  // The folder: hidden, unique per process and per file, in the target's folder, so that the
  // rename stays atomic; a stream's in $TMPDIR.  Named from the process and a counter, not by
  // mkdtemp, whose name is known only once the folder exists (it must be registered before).
  // A name left by a killed process of the same number is passed over.
  const std::string base = stream_ ? temp_folder() + "/vitrail-stream-" : folder_of(target_) + "/.vitrail-";
  int e = 0;
  for (int attempt = 0; attempt < 100; ++attempt) {
    folder_ = base + std::to_string(::getpid()) + "-" + std::to_string(temp_counter.fetch_add(1));
    // The file's own name inside: short, whatever the target's (a name over NAME_MAX, 255
    // bytes, would make a valid output path fail), with the suffix the writer may want.
    temp_ = folder_ + "/output" + suffix;
    if (make_live_folder(temp_, folder_)) return;
    e = errno;
    if (e != EEXIST) break;
  }
  status_ = stream_ ? Error::output(target_, "cannot make a temporary file for it in '" + temp_folder() + "': " +
                                                 std::strerror(e))
                    : Error::output(final_, "cannot make a temporary file beside it in '" + folder_of(target_) +
                                                "': " + std::strerror(e));
  folder_.clear();
}

AtomicFile::~AtomicFile() {
  if (folder_.empty()) return;
  if (!committed_ || stream_) ::unlink(temp_.c_str());
  ::rmdir(folder_.c_str());
  unregister_live(temp_);
}

namespace {

Status copy_into_stream(const std::string& temp, const std::string& final, const std::string& shown) {
  const int in = ::open(temp.c_str(), O_RDONLY);
  if (in < 0) return Error::output(shown, std::string("temporary file vanished: ") + std::strerror(errno));
  const bool to_stdout = final == "-";
  const int out = to_stdout ? STDOUT_FILENO : ::open(final.c_str(), O_WRONLY | O_NOCTTY);
  if (out < 0) {
    const int e = errno;
    ::close(in);
    return Error::output(shown, std::string("cannot open for writing: ") + std::strerror(e));
  }
  std::vector<char> buf(1 << 20);
  Status result;
  for (;;) {
    const ssize_t n = ::read(in, buf.data(), buf.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      result = Error::output(shown, std::string("cannot read the temporary file: ") + std::strerror(errno));
      break;
    }
    if (n == 0) break;
    if (const int e = write_all(out, buf.data(), static_cast<std::size_t>(n))) {
      result = Error::output(shown, std::string("write failed: ") + std::strerror(e));
      break;
    }
  }
  ::close(in);
  if (!to_stdout && ::close(out) != 0 && result.ok())
    result = Error::output(shown, std::string("write failed: ") + std::strerror(errno));
  return result;
}

} // namespace

Status AtomicFile::commit() {
  VT_TRY(status_);
  if (stream_) {
    VT_TRY(copy_into_stream(temp_, final_, target_));
    committed_ = true;
    return {};
  }
  const int fd = ::open(temp_.c_str(), O_RDONLY);
  if (fd < 0) return Error::output(final_, std::string("temporary file vanished: ") + std::strerror(errno));
  const bool synced = ::fsync(fd) == 0;
  const int sync_errno = errno;
  ::close(fd);
  if (!synced)
    return Error::output(final_, std::string("cannot flush to disk: ") + std::strerror(sync_errno));
  // Never rename over a device or a pipe that appeared since the check.
  struct stat st {};
  if (::stat(target_.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    return Error::output(final_, "is not a regular file: it is not replaced");
  if (::rename(temp_.c_str(), target_.c_str()) != 0)
    return Error::output(final_, std::string("cannot rename into place: ") + std::strerror(errno));
  committed_ = true;
  ::rmdir(folder_.c_str());
  return {};
}

Status write_file_atomically(const std::string& path, const std::string& bytes, PendingFiles* defer) {
  auto file = std::make_unique<AtomicFile>(path);
  VT_TRY(file->status());
  const int fd = ::open(file->temp_path().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) return Error::output(path, std::string("cannot write: ") + std::strerror(errno));
  const int err = write_all(fd, bytes.data(), bytes.size());
  if (::close(fd) != 0 && err == 0) return Error::output(path, std::string("cannot write: ") + std::strerror(errno));
  if (err != 0) return Error::output(path, std::string("cannot write: ") + std::strerror(err));
  if (defer) {
    defer->push_back(std::move(file));
    return {};
  }
  return file->commit();
}

Status commit_all(PendingFiles& files) {
  for (auto& f : files) VT_TRY(f->commit());
  files.clear();
  return {};
}

std::string output_file_key(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(fs::path(path), ec);
  return ec ? fs::path(path).lexically_normal().string() : c.string();
}

Status check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  std::vector<std::string> keys;
  for (const auto& o : outputs) keys.push_back(o.second.empty() ? "" : output_file_key(o.second));
  for (std::size_t i = 0; i < outputs.size(); ++i)
    for (std::size_t j = i + 1; j < outputs.size(); ++j) {
      if (keys[i].empty() || keys[j].empty()) continue;
      // A sink takes any number of outputs.
      if (keys[i] == keys[j] && keys[i] != "/dev/null")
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
  if (path == "-") return {};
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) return Error::output(path, "is a folder, not a file");
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
      if (::access(path.c_str(), W_OK) != 0) return Error::output(path, "is not writable");
      return {}; // written to directly, never renamed over
    }
    if (!S_ISREG(st.st_mode)) return Error::output(path, "is a block device or a socket: vitrail does not write to it");
  }
  // The rename happens where the chain of links ends.
  const std::string target = link_target(path);
  const std::string via = target == path ? "" : " (where its link points, '" + target + "')";
  std::string folder = folder_of(target);
  if (::stat(folder.c_str(), &st) != 0) {
    if (errno == ENOTDIR) return Error::output(path, "folder '" + folder + "'" + via + " is not a folder (part of it is a file)");
    if (!folders_may_be_made) return Error::output(path, "folder '" + folder + "'" + via + " does not exist");
    // The folders will be made: what must exist, and be writable, is the nearest ancestor.
    while (::stat(folder.c_str(), &st) != 0) {
      if (errno == ENOTDIR) return Error::output(path, "folder '" + folder + "' is not a folder (part of it is a file)");
      const std::string up = folder_of(folder);
      if (up == folder) return Error::output(path, "folder '" + folder + "' does not exist");
      folder = up;
    }
  }
  if (!S_ISDIR(st.st_mode)) return Error::output(path, "folder '" + folder + "'" + via + " is not a folder (it is a file)");
  if (::access(folder.c_str(), W_OK) != 0)
    return Error::output(path, "folder '" + folder + "'" + via + " is not writable");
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

void set_interrupt_hint(const std::string& line, int fd) {
  hint_length.store(0);
  if (line.empty()) return;
  const std::string text = "\n" + line + "\n"; // after a progress bar's carriage return
  const std::size_t n = std::min(text.size(), sizeof hint_text);
  std::memcpy(hint_text, text.data(), n);
  hint_fd.store(fd);
  hint_length.store(static_cast<int>(n));
}

TempFileCleanup::TempFileCleanup(std::string path) : path_(std::move(path)) { register_live(path_); }

TempFileCleanup::~TempFileCleanup() { unregister_live(path_); }

} // namespace vitrail
