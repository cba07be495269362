// The fuzzers' one scratch file: the readers under test take a path, so each input is written
// to a file of this process (made once with mkstemps, removed at exit) and read back.  Its
// name ends in a fixed "-input", not in mkstemp's random letters: readers may judge a file by
// its name's last letters (lib/core/image_input.hpp), and a run whose name happened to end in
// "Qt" or "mpg" would find what its replay under another name cannot: the likely cause of the
// map_source crash of 2026-12-21 (at 1223517) that did not replay.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace vitrail::fuzz {

inline const std::string& scratch_path() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    std::string p = std::string(dir && *dir ? dir : "/tmp") + "/vitrail-fuzz-XXXXXX-input";
    const int fd = ::mkstemps(p.data(), 6);
    if (fd < 0) {
      std::perror("vitrail fuzz: mkstemps");
      std::abort();
    }
    ::close(fd);
    static std::string to_remove;
    to_remove = p;
    std::atexit([] { ::unlink(to_remove.c_str()); });
    return p;
  }();
  return path;
}

// Replaces the scratch file's contents with the input; aborts if it cannot (not a finding).
inline const std::string& write_scratch(const std::uint8_t* data, std::size_t size) {
  const std::string& path = scratch_path();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || (size && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
    std::perror("vitrail fuzz: writing the scratch file");
    std::abort();
  }
  return path;
}

} // namespace vitrail::fuzz
