// --config FILE: options read from a TOML file.  The command line wins: the caller applies
// these values first and the command line's over them.
//
// The file is a practical subset of TOML, read by hand (no dependency):
//   * '#' starts a comment, on its own line or after a value; blank lines are ignored; CRLF
//     line ends and a UTF-8 byte-order mark are accepted.
//   * `key = value`, one per line.  The key is an option's long name without the dashes
//     (`ior`, `light-dir`), bare (letters, digits, '-', '_') or quoted ("ior", 'ior').
//     Dotted keys are not supported.
//   * Values:
//       - basic strings "..." with the escapes \" \\ \n \t \r \b \f \uXXXX \UXXXXXXXX;
//         literal strings '...' (no escapes); multi-line strings are not supported;
//       - integers and floats as TOML writes them (+/-, exponent, '_' between digits);
//         hexadecimal, octal and binary integers are not supported; inf and nan are
//         rejected (no option takes them);
//       - true / false, for flags only: true sets the flag, false leaves it off;
//       - arrays of exactly three numbers, for vector options, on one line:
//         light-dir = [0.3, 0.45, -1]; a string "0.3,0.45,-1" works too;
//       - bare TOML dates and times (date = 2024-06-21, from = 06:30,
//         time = 2024-06-21T12:00+02:00), passed on as written;
//     Numbers and strings may be given to any option but a flag: the text is checked as if
//     it had been typed after --name.  Inline tables are not supported.
//   * Tables [segment], [relight], [render], [sequence], [sun] hold options for that command
//     only.  Top-level keys (which TOML puts before any table) apply to every command that
//     takes them, so one file can serve several commands: a top-level option that the
//     running command does not take is skipped.  In the running command's own table, an
//     option it does not take is an error.  The table of another command is skipped (its
//     values are neither applied nor checked) but its keys must be option names.  Any other
//     table, and [[arrays of tables]], are errors; so is a table given twice.
//   * A key given twice in the same table (or twice at top level) is an error.  The same key
//     at top level and in the command's table is fine: both are returned, in file order, so
//     the table's value is applied last and wins.
//
// Errors (each one line):
//   * a missing or unreadable file, or one over 1 MiB: ErrorKind::input, subject = path;
//   * anything wrong inside it (syntax, an unknown option, a value set_param refuses):
//     ErrorKind::usage, subject "FILE:LINE", e.g. "vitrail.toml:3: unknown option 'iorr'",
//     "vitrail.toml:4: --ior: must be in [1, 4] (got '0.5')".
#pragma once

#include "core/result.hpp"
#include "params/param_table.hpp"

#include <string>
#include <vector>

namespace vitrail {

// A value from the file for one option, as the text set_param accepts ("0.3,0.45,-1",
// "true"), with the line it came from (1-based).
struct ConfigValue {
  const ParamDef* def;
  std::string text;
  int line;
};

// The values in `path` that apply to the command `command_bit` (a Command bit, named
// `command_name` in messages), in file order.  Every returned value has been checked with
// set_param.
Result<std::vector<ConfigValue>> read_config_file(const std::string& path, unsigned command_bit,
                                                  const std::string& command_name);

} // namespace vitrail
