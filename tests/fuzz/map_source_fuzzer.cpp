// libFuzzer target: the bytes of a map source file, of any format OIIO reads (the file has no
// extension, so every reader gets its chance, as with a misnamed file), through
// read_map_source with a 1 Mpixel --max-pixels.  Seeds: tests/fuzz/seeds/map_source/.
#include "fuzz/fuzz_checks.hpp"
#include "fuzz/fuzz_temp_file.hpp"

#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = vitrail::fuzz::write_scratch(data, size);
  const std::string bad = vitrail::fuzz::check_map_source_file(path);
  if (!bad.empty()) {
    std::fprintf(stderr, "map_source_fuzzer: %s\n", bad.c_str());
    std::abort();
  }
  return 0;
}
