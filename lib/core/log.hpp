// Human messages from the library go through a Log, so that the CLI decides where they go
// (stderr, or nowhere with --quiet) and the library never prints.
#pragma once

#include <functional>
#include <string>

namespace vitrail {

struct Log {
  std::function<void(const std::string&)> info;    // progress and notes
  std::function<void(const std::string&)> warning; // something was fixed up or fell back

  void note(const std::string& m) const { if (info) info(m); }
  void warn(const std::string& m) const { if (warning) warning(m); }
};

} // namespace vitrail
