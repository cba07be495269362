// Some image libraries print their own diagnostics on stderr (libpng's "libpng error: ..."),
// on top of the error that OIIO hands back to us.  vitrail promises one clear line per
// failure, so decoding runs with stderr pointed at /dev/null; the library's message still
// reaches the user through OIIO's geterror() in vitrail's own error line.
#pragma once

#include <cstdio>

namespace vitrail {

// The process's real standard error, kept open on a separate descriptor: vitrail's own
// messages go there, so that a QuietStderr scope on one thread (decoding an input) never
// swallows another thread's error line.  Call once early (the CLI does, at start-up).
std::FILE* user_stderr();

class QuietStderr {
public:
  QuietStderr();
  ~QuietStderr();
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;
};

} // namespace vitrail
