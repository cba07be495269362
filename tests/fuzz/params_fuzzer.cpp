// libFuzzer target: option and config parsing.  Every input is used three ways: as the text
// of every option in the table (set_param, param_text round trip), as a vector (parse_vec3),
// and as a --config TOML file for every command (read_config_file).
// Seeds: tests/fuzz/seeds/params/.
#include "fuzz/fuzz_checks.hpp"
#include "fuzz/fuzz_temp_file.hpp"

#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string bad = vitrail::fuzz::check_option_text(text);
  if (bad.empty()) bad = vitrail::fuzz::check_config_file(vitrail::fuzz::write_scratch(data, size));
  if (!bad.empty()) {
    std::fprintf(stderr, "params_fuzzer: %s\n", bad.c_str());
    std::abort();
  }
  return 0;
}
