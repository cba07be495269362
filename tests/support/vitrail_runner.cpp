#include "support/vitrail_runner.hpp"

#include "cli.hpp"
#include "support/test_support.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dlfcn.h>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define VT_LSAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define VT_LSAN 1
#endif
#endif
#ifdef VT_LSAN
#include <sanitizer/lsan_interface.h>
#endif

extern char** environ;

namespace vitrail::test {
namespace {

using Clock = std::chrono::steady_clock;

int zygote_socket = -1;
std::mutex runner_mutex; // one run at a time goes through the zygote

// ---- the request: what a run needs besides its three descriptors -----------------------
struct Request {
  std::vector<std::string> args, env;
  std::string cwd;
  long long max_file_bytes = -1;
};

void put_u64(std::string& b, std::uint64_t v) { b.append(reinterpret_cast<const char*>(&v), sizeof v); }
void put_str(std::string& b, const std::string& s) {
  put_u64(b, s.size());
  b += s;
}
void put_list(std::string& b, const std::vector<std::string>& l) {
  put_u64(b, l.size());
  for (const auto& s : l) put_str(b, s);
}

struct Reader {
  const std::string& b;
  std::size_t at = 0;
  bool ok = true;
  std::uint64_t u64() {
    std::uint64_t v = 0;
    if (at + sizeof v > b.size()) return ok = false, 0;
    std::memcpy(&v, b.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
  std::string str() {
    const std::uint64_t n = u64();
    if (!ok || at + n > b.size()) return ok = false, std::string();
    std::string s = b.substr(at, n);
    at += n;
    return s;
  }
  std::vector<std::string> list() {
    std::vector<std::string> l(u64());
    for (auto& s : l) s = str();
    return l;
  }
};

std::string encode(const Request& r) {
  std::string b;
  put_list(b, r.args);
  put_list(b, r.env);
  put_str(b, r.cwd);
  put_u64(b, static_cast<std::uint64_t>(r.max_file_bytes));
  return b;
}

bool decode(const std::string& b, Request& r) {
  Reader in{b};
  r.args = in.list();
  r.env = in.list();
  r.cwd = in.str();
  r.max_file_bytes = static_cast<long long>(in.u64());
  return in.ok;
}

bool write_all(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w, n -= static_cast<std::size_t>(w);
  }
  return true;
}

bool read_all(int fd, void* data, std::size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t r = ::read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r, n -= static_cast<std::size_t>(r);
  }
  return true;
}

// The body's length travels with the three descriptors (SCM_RIGHTS), then the body.
bool send_request(int sock, const Request& r, const int fds[3]) {
  const std::string body = encode(r);
  std::uint64_t len = body.size();
  iovec iov{&len, sizeof len};
  alignas(cmsghdr) char control[CMSG_SPACE(3 * sizeof(int))] = {};
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  cmsghdr* c = CMSG_FIRSTHDR(&msg);
  c->cmsg_level = SOL_SOCKET;
  c->cmsg_type = SCM_RIGHTS;
  c->cmsg_len = CMSG_LEN(3 * sizeof(int));
  std::memcpy(CMSG_DATA(c), fds, 3 * sizeof(int));
  ssize_t s;
  do s = ::sendmsg(sock, &msg, MSG_NOSIGNAL);
  while (s < 0 && errno == EINTR);
  return s == static_cast<ssize_t>(sizeof len) && write_all(sock, body.data(), body.size());
}

bool receive_request(int sock, Request& r, int fds[3]) {
  std::uint64_t len = 0;
  iovec iov{&len, sizeof len};
  alignas(cmsghdr) char control[CMSG_SPACE(3 * sizeof(int))] = {};
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  ssize_t n;
  do n = ::recvmsg(sock, &msg, MSG_CMSG_CLOEXEC);
  while (n < 0 && errno == EINTR);
  if (n != static_cast<ssize_t>(sizeof len)) return false;
  const cmsghdr* c = CMSG_FIRSTHDR(&msg);
  if (!c || c->cmsg_type != SCM_RIGHTS || c->cmsg_len != CMSG_LEN(3 * sizeof(int))) return false;
  std::memcpy(fds, CMSG_DATA(c), 3 * sizeof(int));
  std::string body(len, '\0');
  return read_all(sock, body.data(), body.size()) && decode(body, r);
}

// ---- the child's side ----------------------------------------------------------------------
// What every run's process does before the program starts, in either mode: its standard
// descriptors, the file-size limit, the environment on top of what it has.
void become_child(const int fds[3], long long max_file_bytes) {
  ::dup2(fds[0], 0);
  ::dup2(fds[1], 1);
  ::dup2(fds[2], 2);
  if (max_file_bytes >= 0) {
    ::signal(SIGXFSZ, SIG_IGN); // an ignored disposition survives exec, too
    const rlimit rl{static_cast<rlim_t>(max_file_bytes), static_cast<rlim_t>(max_file_bytes)};
    ::setrlimit(RLIMIT_FSIZE, &rl);
  }
}

[[noreturn]] void run_in_worker(const Request& r, const int fds[3]) {
  for (int sig = 1; sig < NSIG; ++sig)
    if (sig != SIGKILL && sig != SIGSTOP) ::signal(sig, SIG_DFL);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  become_child(fds, r.max_file_bytes);
  ::close_range(3, ~0u, 0); // the zygote's socket and everything else, as exec would
  ::clearenv();
  static std::vector<std::string> env; // putenv keeps the pointers
  env = r.env;
  for (auto& e : env) ::putenv(e.data());
  if (::chdir(r.cwd.c_str()) != 0) ::_exit(126);
  std::vector<std::string> args = r.args;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int code = vitrail::cli::run(static_cast<int>(args.size()), argv.data());
  std::cout.flush();
  std::fflush(nullptr);
#ifdef VT_LSAN
  __lsan_do_leak_check(); // what exit() would have run: a leak ends the run with ASan's status
#endif
  ::_exit(code);
}

[[noreturn]] void zygote_loop(int sock, pid_t parent) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(0);
  for (;;) {
    Request r;
    int fds[3] = {-1, -1, -1};
    if (!receive_request(sock, r, fds)) ::_exit(0); // the test process is done
    const pid_t pid = ::fork();
    if (pid == 0) run_in_worker(r, fds);
    for (int fd : fds) ::close(fd);
    std::int64_t reply = pid;
    if (!write_all(sock, &reply, sizeof reply)) ::_exit(0);
    int status = 0;
    if (pid > 0)
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
    reply = pid > 0 ? status : -1;
    if (!write_all(sock, &reply, sizeof reply)) ::_exit(0);
  }
}

int threads_in_this_process() {
  std::ifstream f("/proc/self/status");
  for (std::string line; std::getline(f, line);)
    if (line.rfind("Threads:", 0) == 0) return std::atoi(line.c_str() + 8);
  return -1;
}

// ---- the test's side -----------------------------------------------------------------------
void fill_result(RunResult& r, int status) {
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
}

// Waits for the run's end, sending the timeout's SIGKILL and the options' signal on the way.
// `ended` polls for the end without blocking longer than the given microseconds.
template <class Ended>
void supervise(pid_t pid, const RunOptions& o, Clock::time_point t0, RunResult& r, Ended ended) {
  bool signalled = false;
  for (;;) {
    const long wait_us = o.send_signal_when && !signalled ? 300 : 2000;
    if (ended(wait_us)) break;
    r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    if (o.timeout_s > 0 && r.seconds > o.timeout_s && !r.timed_out) {
      r.timed_out = true;
      ::kill(pid, SIGKILL);
    }
    if (!signalled && o.send_signal_when) {
      if (const int sig = o.send_signal_when()) {
        ::kill(pid, sig);
        signalled = true;
      }
    }
  }
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
}

void run_exec(const std::vector<std::string>& args, const RunOptions& o, const int fds[3], RunResult& r) {
  std::vector<std::string> copy = args;
  std::string exe = VITRAIL_EXE;
  std::vector<char*> argv{exe.data()};
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto t0 = Clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    become_child(fds, o.max_file_bytes);
    for (const auto& e : o.env) {
      const auto eq = e.find('=');
      ::setenv(e.substr(0, eq).c_str(), e.substr(eq + 1).c_str(), 1);
    }
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  supervise(pid, o, t0, r, [&](long us) {
    const pid_t w = ::waitpid(pid, &status, WNOHANG);
    if (w == pid || (w < 0 && errno != EINTR)) return true;
    std::this_thread::sleep_for(std::chrono::microseconds(us));
    return false;
  });
  fill_result(r, status);
}

// Returns false when the run could not be started (then it may be made by exec instead).
bool run_zygote(const std::vector<std::string>& args, const RunOptions& o, const int fds[3], RunResult& r) {
  std::lock_guard<std::mutex> lock(runner_mutex);
  Request q;
  q.args.push_back(VITRAIL_EXE);
  q.args.insert(q.args.end(), args.begin(), args.end());
  for (char** e = environ; *e; ++e) {
    const std::string kv = *e;
    bool overridden = false;
    for (const auto& x : o.env) overridden |= kv.compare(0, x.find('=') + 1, x, 0, x.find('=') + 1) == 0;
    if (!overridden) q.env.push_back(kv);
  }
  q.env.insert(q.env.end(), o.env.begin(), o.env.end());
  char cwd[4096];
  q.cwd = ::getcwd(cwd, sizeof cwd) ? cwd : "/";
  q.max_file_bytes = o.max_file_bytes;
  const auto t0 = Clock::now();
  std::int64_t pid = -1;
  if (!send_request(zygote_socket, q, fds) || !read_all(zygote_socket, &pid, sizeof pid) || pid <= 0) return false;
  std::int64_t status = -1;
  bool lost = false;
  supervise(static_cast<pid_t>(pid), o, t0, r, [&](long us) {
    pollfd p{zygote_socket, POLLIN, 0};
    const timespec ts{0, us * 1000};
    if (::ppoll(&p, 1, &ts, nullptr) <= 0) return false;
    lost = !read_all(zygote_socket, &status, sizeof status);
    return true;
  });
  if (lost || status < 0) {
    r.exit_code = -1;
    r.err = "vitrail_runner: the zygote was lost during the run";
    ::close(zygote_socket);
    zygote_socket = -1;
    return true; // started: running it again could repeat what it did
  }
  fill_result(r, static_cast<int>(status));
  return true;
}

bool exec_everywhere() {
  const char* v = std::getenv("VITRAIL_TEST_EXEC");
  return v && *v && std::string(v) != "0";
}

} // namespace

std::vector<std::string> RunResult::err_lines() const {
  std::vector<std::string> lines;
  std::istringstream in(err);
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) lines.push_back(l);
  return lines;
}

void start_vitrail_runner(int argc, char** argv) {
  for (int k = 1; k < argc; ++k)
    if (std::strcmp(argv[k], "--gtest_list_tests") == 0) return; // test discovery runs nothing
  if (exec_everywhere()) return;
  // The zygote must be forked from a process with one thread: a fork copies only the calling
  // thread, and a worker would carry the others' records without them (LeakSanitizer then
  // waits on each at every exit, and says so on stderr).  main() has started none, but a
  // library may have, in its constructor: liblog4cplus, which OpenImageIO brings in through
  // OpenVDB, starts an idle pool of 4.  vitrail never logs through it, so it is shut down
  // here, through the library's own call, looked up at run time (no link to it, no header).
  if (threads_in_this_process() > 1) {
    using Shutdown = void (*)();
    if (auto shutdown = reinterpret_cast<Shutdown>(::dlsym(RTLD_DEFAULT, "_ZN9log4cplus18shutdownThreadPoolEv")))
      shutdown();
    // Joined threads leave the process's task list a moment after pthread_join returns.
    for (int k = 0; k < 200 && threads_in_this_process() > 1; ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (const int n = threads_in_this_process(); n != 1) {
    std::fprintf(stderr, "vitrail_runner: %d threads before the tests start; every run will exec %s\n", n,
                 VITRAIL_EXE);
    return;
  }
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) return;
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) return;
  if (pid == 0) {
    ::close(sv[0]);
    zygote_loop(sv[1], parent);
  }
  ::close(sv[1]);
  zygote_socket = sv[0];
}

const char* vitrail_runner_mode() { return zygote_socket >= 0 ? "zygote" : "exec"; }

RunResult run_vitrail(const std::vector<std::string>& args, const RunOptions& o) {
  TempDir io;
  const std::string in_path = io.file("stdin"), out_path = io.file("stdout"), err_path = io.file("stderr");
  write_file(in_path, o.stdin_data);
  const int fds[3] = {::open(in_path.c_str(), O_RDONLY | O_CLOEXEC),
                      ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644),
                      ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644)};
  RunResult r;
  const bool zygote = !o.exec && zygote_socket >= 0;
  if (!zygote || !run_zygote(args, o, fds, r)) {
    if (zygote) {
      std::fprintf(stderr, "vitrail_runner: the zygote is gone; running %s from now on\n", VITRAIL_EXE);
      ::close(zygote_socket);
      zygote_socket = -1;
    }
    r = RunResult{};
    run_exec(args, o, fds, r); // dup2 in the child drops the descriptors' close-on-exec
  }
  for (int fd : fds) ::close(fd);
  r.out = read_file(out_path);
  if (r.err.empty()) r.err = read_file(err_path);
  return r;
}

RunResult run_vitrail(const std::vector<std::string>& args, const std::string& stdin_data) {
  RunOptions o;
  o.stdin_data = stdin_data;
  return run_vitrail(args, o);
}

} // namespace vitrail::test
