// Atomic outputs: a committed file is the only thing left, an uncommitted one leaves nothing,
// and a signal that ends the process while writers are starting leaves no temporary file
// (core/atomic_file.cpp: the private folder, and the handler that waits for a folder being
// made).
#include "core/atomic_file.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <csignal>
#include <fcntl.h>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace vitrail {
namespace {

constexpr std::size_t file_bytes = 1 << 16;

// Writes `bytes` through an AtomicFile, as a writer library would: it opens the temporary path.
bool write_through(const std::string& path, const std::string& bytes, bool commit) {
  AtomicFile f(path, ".bin");
  if (!f.status().ok()) return false;
  const int fd = ::open(f.temp_path().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  const bool wrote = write_all(fd, bytes.data(), bytes.size()) == 0;
  ::close(fd);
  return wrote && (!commit || f.commit().ok());
}

TEST(AtomicFile, ACommittedFileIsAllThatIsLeftAndAnUncommittedOneLeavesNothing) {
  test::TempDir dir;
  const std::string bytes(1000, 'x');
  ASSERT_TRUE(write_through(dir.file("kept.bin"), bytes, true));
  ASSERT_TRUE(write_through(dir.file("dropped.bin"), bytes, false));
  EXPECT_EQ(test::list_folder(dir.path()), std::vector<std::string>{"kept.bin"});
  EXPECT_EQ(test::read_file(dir.file("kept.bin")), bytes);
  // A folder it cannot write in: the error names the output, and nothing is made.
  const std::string locked = dir.file("locked");
  ASSERT_EQ(::mkdir(locked.c_str(), 0500), 0);
  if (::geteuid() != 0) { // root writes anywhere
    AtomicFile f(locked + "/out.bin");
    ASSERT_FALSE(f.status().ok());
    EXPECT_NE(f.status().error().message.find("cannot make a temporary file beside it"), std::string::npos)
        << f.status().error().message;
    EXPECT_TRUE(test::list_folder(locked).empty());
  }
}

// The race that left a hidden temporary file beside an interrupted sequence's frames: the
// handler removed the temporary files on one thread while a writer on another was opening
// its own.  Each child process runs three writers in a loop and is ended by SIGTERM at a
// different moment; what it leaves must be complete outputs only.
TEST(AtomicFile, ASignalWhileWritersStartLeavesNoTemporaryFile) {
  const std::string bytes(file_bytes, 'v');
  for (int run = 0; run < 40; ++run) {
    test::TempDir dir;
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      install_interrupt_cleanup();
      std::vector<std::thread> writers;
      for (int t = 0; t < 3; ++t)
        writers.emplace_back([&, t] {
          for (int i = 0;; ++i)
            write_through(dir.file("f" + std::to_string(t) + "_" + std::to_string(i) + ".bin"), bytes, true);
        });
      ::usleep(static_cast<useconds_t>(2000 + 250 * run));
      std::raise(SIGTERM);
      ::_exit(3); // not reached: the handler ends the process with the signal
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << "run " << run << ": status " << status;
    for (const std::string& n : test::list_folder(dir.path())) {
      EXPECT_EQ(n.find(".vitrail-"), std::string::npos) << "run " << run << ": " << n << " was left";
      struct stat st {};
      if (n[0] != '.' && ::stat(dir.file(n).c_str(), &st) == 0) {
        EXPECT_EQ(static_cast<std::size_t>(st.st_size), file_bytes) << "run " << run << ": " << n << " is partial";
      }
    }
  }
}

} // namespace
} // namespace vitrail
