// The one table of parameters.  Each entry gives an option's name, type, range, default and
// help, and where its value lives in Params.  Command-line parsing, validation, --help,
// --json and output metadata are all generated from it; nothing else repeats a default or a
// range.
#pragma once

#include "core/json.hpp"
#include "core/result.hpp"
#include "params/params.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace vitrail {

// Subcommands, as bits: which commands take a parameter.
enum Command : unsigned {
  cmd_segment = 1u << 0,
  cmd_relight = 1u << 1,
  cmd_render = 1u << 2,
  cmd_sequence = 1u << 3,
  cmd_sun = 1u << 4,
};
constexpr unsigned cmd_lighting = cmd_relight | cmd_render | cmd_sequence; // take a map and light it
constexpr unsigned cmd_all = cmd_segment | cmd_lighting | cmd_sun;

// choice: one of ParamDef::choices; text: any non-empty string (a date, a duration, a shard);
// path: a file's path (or a palette's name), which the shell completes as a file name.
enum class ParamType { real, integer, vec3, choice, text, path, flag };

// Where a parameter's value lives in Params (a captureless lambda per entry).
using Accessor = std::variant<double& (*)(Params&), std::optional<double>& (*)(Params&),
                              std::int64_t& (*)(Params&), Vec3& (*)(Params&),
                              std::optional<Vec3>& (*)(Params&), std::string& (*)(Params&),
                              bool& (*)(Params&)>;

// Extra check on a vector value: returns an error message, or nullptr when fine.
using VecCheck = const char* (*)(const Vec3&);
// Extra check on a text value (a date, a duration): returns an error message, "" when fine.
using TextCheck = std::string (*)(const std::string&);
// Extra check on a number, before its range: a message with a hint for a value that cannot
// be meant ("" when fine).
using RealCheck = std::string (*)(double);

constexpr double unbounded_lo = 1, unbounded_hi = 0; // lo > hi: no range

struct ParamDef {
  const char* name;          // long option, without the leading dashes
  ParamType type;
  unsigned commands;         // Command bits
  const char* group;         // help section
  const char* default_text;  // parsed like user input; nullptr: none (optional or derived)
  const char* help;          // one sentence; the default and range are appended by help_text
  double lo = 0, hi = 0;     // inclusive range for real and integer; lo > hi: unbounded
  const char* choices = nullptr; // choice: '|'-separated
  VecCheck check = nullptr;  // vec3: extra check (non-zero, in the room, ...)
  Accessor at = static_cast<bool& (*)(Params&)>(nullptr);
  // false for parameters that cannot change an output (--threads): left out of metadata,
  // so that outputs are byte-identical whatever their value.
  bool recorded = true;
  TextCheck text_check = nullptr; // text: syntax check, so that errors come at parse time
  RealCheck real_check = nullptr; // real: a hint for a value out of its range

  bool bounded() const { return lo <= hi; }
  std::vector<std::string> choice_list() const;
};

const std::vector<ParamDef>& param_table();

// Sections of the table defined beside the code they configure.
void add_segment_params(std::vector<ParamDef>& table);  // lib/params/segment_params.cpp
void add_sequence_params(std::vector<ParamDef>& table); // lib/params/sequence_params.cpp
void add_room_params(std::vector<ParamDef>& table);     // lib/params/room_params.cpp
const ParamDef* find_param(std::string_view name);

// Params with every default of the table applied (optional parameters stay unset).
Params default_params();

// Puts the parameter back to the table's default (unset, for an optional one).
void reset_param(Params& params, const ParamDef& def);

// Parses `text` as the parameter's value, validates it against the table and stores it.
// Errors are usage errors naming the option ('--ior: ...').  (lib/params/param_values.cpp)
Status set_param(Params& params, const ParamDef& def, std::string_view text);

// The current value as JSON (null for an unset optional).
Json param_json(const Params& params, const ParamDef& def);

// The current value as text in the syntax set_param() accepts, its inverse: what a config or a
// command line would give for it (nullopt for an unset optional or an empty text).  The
// browser window prints its command line with it; the tests write configs with it.
std::optional<std::string> param_text(const Params& params, const ParamDef& def);

// Help text for --help: the entry's help with its default, range or choices appended.
// (This and the JSON below: lib/params/param_report.cpp.)
std::string help_text(const ParamDef& def);

// The parameters of a command as a JSON object (for --json and metadata), unset optionals
// omitted, flags that only steer the program (--json, --quiet) and parameters that cannot
// change the output (--threads) left out.
// With `with_segmentation` false (a sequence lit from a map source: nothing was segmented),
// the options that only segmentation uses are left out.
Json params_json(const Params& params, unsigned command, bool with_segmentation = true);

// Parses 'x,y,z'.
std::optional<Vec3> parse_vec3(std::string_view text);
std::string format_number(double v); // every digit that matters (metadata, --json, ranges)
// For messages to a person: at most `decimals` decimals, trailing zeros dropped (2.4, not
// 2.35242853).
std::string format_for_people(double v, int decimals = 1);

} // namespace vitrail
