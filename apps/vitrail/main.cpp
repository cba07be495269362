#include "cli.hpp"

int main(int argc, char** argv) { return vitrail::cli::run(argc, argv); }
