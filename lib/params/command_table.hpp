// The commands, declared once like the options (param_table.hpp): their names, what they do,
// what they take and write.  The CLI builds its subcommands from this table, and the man page
// and the shell completion are generated from it and from the parameter table, so that none
// of them can drift from --help.
#pragma once

#include <vector>

namespace vitrail {

struct CommandDef {
  const char* name;
  unsigned bit;             // Command (param_table.hpp)
  const char* summary;      // one line, lower case, no final stop
  const char* input_name;   // the positional argument, nullptr for none (sun)
  const char* input_help;
  bool many_inputs;         // several inputs (a batch) are allowed
  const char* output_help;  // -o, nullptr for none (sun)
};

const std::vector<CommandDef>& command_table();

// What vitrail is, for --help's first line and the man page's NAME.
const char* program_summary();
// After the commands in --help: the exit status and where the options are.
const char* program_footer();

} // namespace vitrail
