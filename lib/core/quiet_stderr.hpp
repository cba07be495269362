// Some image libraries print their own diagnostics on stderr (libpng's "libpng error: ..."),
// on top of the error that OIIO hands back to us.  vitrail promises one clear line per
// failure, so decoding runs with stderr pointed at /dev/null; the library's message still
// reaches the user through OIIO's geterror() in vitrail's own error line.
#pragma once

namespace vitrail {

class QuietStderr {
public:
  QuietStderr();
  ~QuietStderr();
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;
};

} // namespace vitrail
