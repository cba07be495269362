// Outputs are written atomically: to a temporary file in the destination's folder (alone in
// a hidden folder of its own, .vitrail-PID-N), then renamed over the destination.  An interrupted or failed run never leaves a truncated
// output and never touches an existing file until the new one is complete.
//
// Destinations that are not plain files (design.md section 4):
// - a symbolic link is written through: the temporary file goes in the folder of the file it
//   points to (followed to the end of the chain), which is renamed over; the link stays;
// - a character device or a FIFO (/dev/null, /dev/stdout on a pipe or terminal) and '-'
//   (standard output) are streams: the complete file is written to a temporary file in
//   $TMPDIR first, then copied into the stream on commit, and nothing is ever renamed over
//   them.
#pragma once

#include "core/result.hpp"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace vitrail {

class AtomicFile {
public:
  // `suffix` ends the temporary name, for writers that choose the format by extension.
  explicit AtomicFile(std::string final_path, const std::string& suffix = ".tmp");
  ~AtomicFile(); // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Why the temporary file could not be set up (a stream's temporary in $TMPDIR); writers
  // check it before writing to temp_path().
  const Status& status() const { return status_; }
  const std::string& temp_path() const { return temp_; }
  const std::string& final_path() const { return final_; }
  // The file that the rename replaces (the end of a link chain), or the stream written to.
  const std::string& target_path() const { return target_; }
  bool is_stream() const { return stream_; }
  // Plain file or link: fsyncs the temporary file and renames it over the target.
  // Stream: copies the temporary file into it, then removes the temporary file.
  Status commit();

private:
  std::string final_, target_, temp_;
  std::string folder_; // the temporary file's own folder (atomic_file.cpp says why)
  Status status_;
  bool stream_ = false;
  bool committed_ = false;
};

// Where a rename must happen for `path` to be written through its links: the end of the
// chain of symbolic links (which need not exist yet: a dangling link creates its target), or
// `path` itself.  Relative link targets are taken from the link's folder.
std::string link_target(const std::string& path);

// True for '-' and for an existing character device or FIFO (after following links): outputs
// that are written to directly, never renamed over.
bool is_stream_destination(const std::string& path);

// Files written but not yet renamed into place, committed together by the caller once every
// part of a job has succeeded (destroying the list removes them instead).
using PendingFiles = std::vector<std::unique_ptr<AtomicFile>>;

// Commits every pending file, in order; stops at the first failure.
Status commit_all(PendingFiles& files);

// Writes `bytes` to `path` atomically (a text output: the cartoon, the cut list); with
// `defer`, the file joins it uncommitted.  Errors name the path.
Status write_file_atomically(const std::string& path, const std::string& bytes, PendingFiles* defer);

// Checks, before any work is done, that `path` can be written: '-', a writable character
// device or FIFO, or a file (through its links) whose folder exists and is writable; never a
// folder, a block device or a socket.  Errors name the path.
// With `folders_may_be_made` (an output template's folders, design.md section 4), a folder
// that does not exist yet is fine if its nearest existing ancestor is a writable folder.
Status check_destination(const std::string& path, bool folders_may_be_made = false);

// Two outputs of one command naming the same file (after resolving "." and links), where the
// later would replace the earlier: a usage error naming both options.  Pairs of (option,
// path); empty paths are skipped.
Status check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs);
// The file an output path names, as check_distinct_outputs compares them: '.', '..' and links
// resolved (the path itself, normalised, where that fails).
std::string output_file_key(const std::string& path);

// A new, private temporary file in $TMPDIR (else /tmp), named vitrail-STEM-XXXXXX plus
// `suffix`: its descriptor, open for writing, and its path in `path`; -1 (errno set) when it
// cannot be made.  The caller closes and removes it.
int make_temp_file(const std::string& stem, const std::string& suffix, std::string& path);
// The folder make_temp_file uses, for messages.
std::string temp_folder();

// Writes all `n` bytes to `fd`, retrying short writes and EINTR: 0, or the errno of the
// failure (EIO for a write that made no progress).
int write_all(int fd, const void* data, std::size_t n);

// Creates the folders of `path` that do not exist yet (mkdir -p); errors name the path.
Status make_output_folders(const std::string& path);

// Installs SIGINT/SIGTERM/SIGHUP handlers that delete every live AtomicFile's temporary
// file and then end the process with the signal's usual status (signals that were ignored
// when the process started stay ignored), and an exit handler that deletes them too, for
// libraries that end the process with exit().
void install_interrupt_cleanup();

// A line that the interrupt handler writes to `fd` before the process ends by the signal
// (a long job saying how to go on from where it stopped); "" removes it.
void set_interrupt_hint(const std::string& line, int fd);

// Registers another temporary file (standard input buffered to disk) for that same removal,
// for the lifetime of this object.  Removing the file itself stays the owner's job.
class TempFileCleanup {
public:
  explicit TempFileCleanup(std::string path);
  ~TempFileCleanup();
  TempFileCleanup(const TempFileCleanup&) = delete;
  TempFileCleanup& operator=(const TempFileCleanup&) = delete;

private:
  std::string path_;
};

} // namespace vitrail
