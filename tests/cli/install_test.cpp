// Installing like a Unix tool (issue 14): `cmake --install` puts the program, its man page and
// its bash completion in place, and the man page and the completion, generated from the
// command and parameter tables, name every command, option and choice that --help does.
#include "params/command_table.hpp"
#include "params/param_table.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace vitrail {
namespace {

std::string roff_option(const std::string& name) {
  std::string out = "\\-\\-";
  for (char c : name) out += c == '-' ? std::string("\\-") : std::string(1, c);
  return out;
}

TEST(Install, TheManPageNamesEveryCommandAndOption) {
  const std::string man = test::read_file(VITRAIL_MAN_PAGE);
  ASSERT_FALSE(man.empty()) << VITRAIL_MAN_PAGE;
  EXPECT_EQ(man.rfind(".TH VITRAIL 1", 0), 0u);
  for (const CommandDef& c : command_table()) EXPECT_NE(man.find(".B vitrail " + std::string(c.name)), std::string::npos) << c.name;
  for (const ParamDef& d : param_table()) {
    EXPECT_NE(man.find(".BR " + roff_option(d.name)), std::string::npos) << d.name;
    // Its help, with the default and range --help appends (hyphens as roff minus signs).
    std::string help;
    for (char ch : help_text(d)) help += ch == '-' ? std::string("\\-") : ch == '\\' ? std::string("\\e") : std::string(1, ch);
    EXPECT_NE(man.find(help), std::string::npos) << d.name;
  }
}

TEST(Install, TheCompletionOffersEveryCommandOptionAndChoice) {
  const std::string bash = test::read_file(VITRAIL_BASH_COMPLETION);
  ASSERT_FALSE(bash.empty()) << VITRAIL_BASH_COMPLETION;
  for (const CommandDef& c : command_table()) EXPECT_NE(bash.find(std::string(" ") + c.name + ")"), std::string::npos) << c.name;
  for (const ParamDef& d : param_table()) {
    EXPECT_NE(bash.find(std::string("--") + d.name), std::string::npos) << d.name;
    for (const auto& choice : d.choice_list()) EXPECT_NE(bash.find(choice), std::string::npos) << d.name << " " << choice;
  }
  // It is valid bash, and it completes: a command's options, an option's choices, commands.
  test::TempDir dir;
  test::write_file(dir.file("check.sh"), std::string("set -e\nsource '") + VITRAIL_BASH_COMPLETION + "'\n" + R"(
COMP_WORDS=(vitrail relight x.exr --mod); COMP_CWORD=3; _vitrail; [ "${COMPREPLY[*]}" = --model ]
COMP_WORDS=(vitrail relight x.exr --model ''); COMP_CWORD=4; _vitrail; [ "${COMPREPLY[*]}" = 'paper physical' ]
COMP_WORDS=(vitrail se); COMP_CWORD=1; _vitrail; [ "${COMPREPLY[*]}" = 'segment sequence' ]
)");
  EXPECT_EQ(std::system(("bash '" + dir.file("check.sh") + "'").c_str()), 0);
}

TEST(Install, PutsTheProgramItsManPageAndItsCompletionInPlace) {
  test::TempDir prefix;
  const std::string cmd = std::string("cmake --install '") + VITRAIL_BINARY_DIR + "' --prefix '" + prefix.path() +
                          "' --component Unspecified >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const char* f : {"bin/vitrail", "share/man/man1/vitrail.1", "share/bash-completion/completions/vitrail"})
    EXPECT_TRUE(test::file_exists(prefix.file(f))) << f;
  EXPECT_EQ(std::system(("'" + prefix.file("bin/vitrail") + "' --version >/dev/null").c_str()), 0);
}

} // namespace
} // namespace vitrail
