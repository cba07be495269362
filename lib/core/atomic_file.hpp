// Outputs are written atomically: to a temporary file in the destination's folder, then
// renamed over the destination.  An interrupted or failed run never leaves a truncated
// output and never touches an existing file until the new one is complete.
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

  const std::string& temp_path() const { return temp_; }
  const std::string& final_path() const { return final_; }
  // fsyncs the temporary file and renames it over the destination.
  Status commit();

private:
  std::string final_, temp_;
  bool committed_ = false;
};

// Files written but not yet renamed into place, committed together by the caller once every
// part of a job has succeeded (destroying the list removes them instead).
using PendingFiles = std::vector<std::unique_ptr<AtomicFile>>;

// Commits every pending file, in order; stops at the first failure.
Status commit_all(PendingFiles& files);

// Checks, before any work is done, that `path` can be created: its folder exists and is
// writable, and it is neither a folder nor a device, pipe or socket (outputs are renamed
// into place).  Errors name the path.
// With `folders_may_be_made` (an output template's folders, design.md section 4), a folder
// that does not exist yet is fine if its nearest existing ancestor is a writable folder.
Status check_destination(const std::string& path, bool folders_may_be_made = false);

// Two outputs of one command naming the same file (after resolving "." and links), where the
// later would replace the earlier: a usage error naming both options.  Pairs of (option,
// path); empty paths are skipped.
Status check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs);

// Creates the folders of `path` that do not exist yet (mkdir -p); errors name the path.
Status make_output_folders(const std::string& path);

// Installs SIGINT/SIGTERM/SIGHUP handlers that delete every live AtomicFile's temporary
// file and then end the process with the signal's usual status (signals that were ignored
// when the process started stay ignored), and an exit handler that deletes them too, for
// libraries that end the process with exit().
void install_interrupt_cleanup();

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
