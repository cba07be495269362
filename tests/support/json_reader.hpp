// A small JSON reader for the tests, written apart from lib/core/json (which only writes), so
// that what vitrail prints is read back by code that did not produce it: --json's JSON
// Lines, sun reports, metadata.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace vitrail::test {

struct JsonValue {
  enum class Kind { null, boolean, number, string, array, object } kind = Kind::null;
  bool boolean = false;
  double number = 0;
  std::string string;
  std::vector<JsonValue> items;                            // array
  std::vector<std::pair<std::string, JsonValue>> members;  // object, in order

  // A member of an object by a dotted path ("frame.light_dir"); nullptr when absent.
  const JsonValue* at(const std::string& path) const;
  // The number at `path`, NaN when absent or not a number.
  double num(const std::string& path) const;
  // The numbers of the array at `path` (empty when absent).
  std::vector<double> nums(const std::string& path) const;
  // The string at `path`, "" when absent.
  std::string str(const std::string& path) const;
};

// Parses one JSON text; nullopt (and `error`) when it is not exactly one JSON value.
std::optional<JsonValue> parse_json(const std::string& text, std::string* error = nullptr);

// --json's output: one JSON object per non-empty line.  A line that does not parse gives
// nullopt for the whole and says which in `error`.
std::optional<std::vector<JsonValue>> parse_json_lines(const std::string& text, std::string* error = nullptr);

} // namespace vitrail::test
