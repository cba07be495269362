// The vitrail command line: a thin layer over lib/.  Options come from the parameter table;
// this file only maps them onto CLI11, runs the command, and turns errors into exit codes
// (0 success, 2 bad usage or parameter, 1 any other failure).
#pragma once

namespace vitrail::cli {

int run(int argc, char** argv);

} // namespace vitrail::cli
