// The one way the tests run vitrail: a command line in, its exit status, signal, standard
// output and standard error out, under optional limits (a time bound, a file-size limit, a
// signal sent mid-run, extra environment).
//
// Every run is a process of its own, as a user's is: its exit, its signals, its descriptors
// and its rlimits are its own.  But it is not a fresh exec of the executable.  A fresh
// `vitrail` spends 0.4 s (more under ASan) in the dynamic loader before main(), binding the
// ~270 libraries that OpenImageIO brings; the suites run vitrail about a thousand times.  So
// each test process forks, before it starts any thread, a small server (the "zygote") with all
// of those libraries already bound; each run is a fork of that server that calls the
// program's own entry point, vitrail::cli::run() (apps/vitrail/cli.cpp; main() is nothing
// else), with the test's current environment and working folder.  A run then costs a fork.
//
// VITRAIL_TEST_EXEC=1 makes every run exec the real executable instead; RunOptions::exec does
// it for one run (the tests that compare the two, and those that must see the binary).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace vitrail::test {

struct RunOptions {
  std::string stdin_data;
  std::vector<std::string> env;     // NAME=VALUE, set in the child on top of the test's own
  long long max_file_bytes = -1;    // RLIMIT_FSIZE in the child (SIGXFSZ ignored: writes fail
                                    // with EFBIG instead of killing it); -1: none
  double timeout_s = 0;             // > 0: SIGKILL after this long; the run counts as timed out
  std::function<int()> send_signal_when; // polled about every 0.3 ms; a signal number sends it once
  bool exec = false;                // run the real executable (fork + exec)
};

struct RunResult {
  int exit_code = -1; // -1: ended by a signal
  int signal = 0;     // the signal that ended it, 0 if none
  bool timed_out = false;
  double seconds = 0;
  std::string out, err;
  std::vector<std::string> err_lines() const; // non-empty lines of stderr
};

RunResult run_vitrail(const std::vector<std::string>& args, const RunOptions& options);
RunResult run_vitrail(const std::vector<std::string>& args, const std::string& stdin_data = "");

// Called by the tests' main() (tests/support/test_main.cpp) before anything else, before the
// tests start a thread.  Does nothing when the zygote cannot be used (then runs exec).
void start_vitrail_runner(int argc, char** argv);

// "zygote" or "exec": how runs are made in this process.
const char* vitrail_runner_mode();

} // namespace vitrail::test
