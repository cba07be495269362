// Human messages from the library go through a Log, so that the CLI decides where they go
// (stderr, or nowhere with --quiet) and the library never prints.
#pragma once

#include <functional>
#include <string>

namespace vitrail {

struct Log {
  std::function<void(const std::string&)> info;    // progress and notes
  std::function<void(const std::string&)> warning; // something was fixed up or fell back
  // Long work: `done` of `total` steps; `final` once at the end (to close a progress bar).
  std::function<void(int done, int total, bool final)> on_progress;

  void note(const std::string& m) const { if (info) info(m); }
  void warn(const std::string& m) const { if (warning) warning(m); }
  void progress(int done, int total, bool final) const { if (on_progress) on_progress(done, total, final); }
};

} // namespace vitrail
