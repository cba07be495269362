// --config files: the TOML subset, which table applies to which command, and errors that
// name FILE:LINE and the option; every option of the table survives a trip through a file.
#include "support/param_text.hpp"
#include "params/config_file.hpp"

#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace vitrail {
namespace {

using test::TempDir;
using test::write_file;

class ConfigFile : public ::testing::Test {
protected:
  // Writes `toml` to a fresh file and reads it for one command.
  Result<std::vector<ConfigValue>> read(const std::string& toml, unsigned command = cmd_relight,
                                        const std::string& name = "relight") {
    write_file(path, toml);
    return read_config_file(path, command, name);
  }
  // The error of a file that must fail, as "FILE:LINE: message" with FILE shortened to "f".
  std::string error_of(const std::string& toml, unsigned command = cmd_relight,
                       const std::string& name = "relight") {
    const auto r = read(toml, command, name);
    if (r.ok()) return "(accepted)";
    EXPECT_EQ(r.error().kind, ErrorKind::usage) << r.error().what();
    std::string what = r.error().what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
    EXPECT_EQ(what.rfind(path + ":", 0), 0u) << "names FILE:LINE: " << what;
    return "f" + what.substr(path.size());
  }
  // "name=text@line, ..." for compact expectations.
  static std::string summary(const std::vector<ConfigValue>& values) {
    std::string s;
    for (const auto& v : values)
      s += (s.empty() ? "" : ", ") + std::string(v.def->name) + "=" + v.text + "@" + std::to_string(v.line);
    return s;
  }
  std::string summary_of(const std::string& toml, unsigned command = cmd_relight,
                         const std::string& name = "relight") {
    const auto r = read(toml, command, name);
    if (!r.ok()) return "error: " + r.error().what();
    return summary(*r);
  }

  TempDir dir;
  std::string path = dir.file("vitrail.toml");
};

TEST_F(ConfigFile, ReadsValuesInFileOrderAsSetParamText) {
  EXPECT_EQ(summary_of("ior = 1.6\n"
                       "tonemap = \"aces\"\n"
                       "light-dir = [0.3, 0.45, -1]\n"
                       "quality = 80\n"
                       "json = true\n"),
            "ior=1.6@1, tonemap=aces@2, light-dir=0.3,0.45,-1@3, quality=80@4, json=true@5");
  EXPECT_EQ(summary_of(""), "");
}

TEST_F(ConfigFile, CommentsBlankLinesCrlfAndByteOrderMark) {
  EXPECT_EQ(summary_of("\xEF\xBB\xBF# a window for the evening\r\n"
                       "\r\n"
                       "   \t\n"
                       "ior = 1.6   # flint glass\r\n"
                       "palette = \"a#b\" # '#' in a string is not a comment\n"
                       "  # indented comment\n"
                       "\n",
                       cmd_render, "render"),
            "ior=1.6@4, palette=a#b@5");
}

TEST_F(ConfigFile, QuotedKeys) {
  EXPECT_EQ(summary_of("\"ior\" = 1.7\n'exposure' = -1\n"), "ior=1.7@1, exposure=-1@2");
}

TEST_F(ConfigFile, BasicStringEscapes) {
  const auto r = read(R"(palette = "q\"b\\s\tt\nn\u00e9\U0001F600")" "\n", cmd_render, "render");
  ASSERT_TRUE(r.ok()) << r.error().what();
  ASSERT_EQ(r->size(), 1u);
  EXPECT_EQ((*r)[0].text, "q\"b\\s\tt\nn\xC3\xA9\xF0\x9F\x98\x80");
}

TEST_F(ConfigFile, LiteralStringsKeepBackslashes) {
  EXPECT_EQ(summary_of(R"(palette = 'C:\glass\night "blue".txt')" "\n", cmd_render, "render"),
            R"(palette=C:\glass\night "blue".txt@1)");
}

TEST_F(ConfigFile, IntegersAndFloats) {
  EXPECT_EQ(summary_of("quality = +90\n"
                       "exposure = -1.5e0\n"
                       "max-pixels = 1_000_000\n"
                       "ior = 1.5E+0\n"
                       "highlight-exponent = 0\n"
                       "light-intensity = 2.5e-05\n"),
            "quality=+90@1, exposure=-1.5e0@2, max-pixels=1000000@3, ior=1.5E+0@4, "
            "highlight-exponent=0@5, light-intensity=2.5e-05@6");
  // An integer option takes an integral value in exponent form, as on the command line.
  EXPECT_EQ(summary_of("max-pixels = 1e8\n"), "max-pixels=1e8@1");
  EXPECT_EQ(error_of("quality = 90.5\n"), "f:1: --quality: expects an integer (got '90.5')");
}

TEST_F(ConfigFile, RejectsInfAndNan) {
  for (const char* v : {"inf", "+inf", "-inf", "nan", "+nan", "-nan"})
    EXPECT_EQ(error_of(std::string("ior = ") + v + "\n"),
              std::string("f:1: --ior: must be a finite number (got '") + v + "')");
  EXPECT_EQ(error_of("light-dir = [0, nan, 1]\n"), "f:1: --light-dir: must be a finite number (got 'nan')");
}

TEST_F(ConfigFile, BooleansAreForFlags) {
  const auto r = read("json = true\nquiet = false\n");
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_EQ(summary(*r), "json=true@1, quiet=false@2");
  Params p = default_params();
  for (const auto& v : *r) ASSERT_TRUE(set_param(p, *v.def, v.text).ok());
  EXPECT_TRUE(p.run.json);
  EXPECT_FALSE(p.run.quiet) << "false leaves the flag off";

  EXPECT_EQ(error_of("json = 1\n"), "f:1: --json: expects true or false (got '1')");
  EXPECT_EQ(error_of("json = \"true\"\n"), "f:1: --json: expects true or false, not a string");
  EXPECT_EQ(error_of("ior = true\n"), "f:1: --ior: expects a number, not a boolean (got true)");
  EXPECT_EQ(error_of("json = True\n"), "f:1: invalid value 'True' (strings need quotes: \"True\")");
}

TEST_F(ConfigFile, VectorsFromArraysOrStrings) {
  EXPECT_EQ(summary_of("light-dir = [0.3, 0.45, -1]\n"
                       "light-color = \"0.5,0.25,1\"\n"
                       "eye = [ 0 , 0 , 2 , ]  # a trailing comma is TOML\n"
                       "view-dir = [0,0,1]\n"),
            "light-dir=0.3,0.45,-1@1, light-color=0.5,0.25,1@2, eye=0,0,2@3, view-dir=0,0,1@4");
  EXPECT_EQ(error_of("light-dir = [1, 2]\n"), "f:1: --light-dir: expects an array of three numbers (got 2)");
  EXPECT_EQ(error_of("light-dir = [1, 2, 3, 4]\n"),
            "f:1: --light-dir: expects an array of three numbers (got 4)");
  EXPECT_EQ(error_of("light-dir = []\n"), "f:1: --light-dir: expects an array of three numbers (got 0)");
  EXPECT_EQ(error_of("light-dir = [\"1\", 2, 3]\n"), "f:1: --light-dir: expects an array of three numbers");
  EXPECT_EQ(error_of("light-dir = [1, [2], 3]\n"), "f:1: nested arrays are not supported");
  EXPECT_EQ(error_of("light-dir = [1, 2, 3\n"), "f:1: unterminated array (arrays end on the line they start)");
  EXPECT_EQ(error_of("light-dir = [1 2 3]\n"), "f:1: expected ',' or ']' in an array, found '2 3]'");
  EXPECT_EQ(error_of("ior = [1, 2, 3]\n"), "f:1: --ior: expects a number, not an array");
  EXPECT_EQ(error_of("light-dir = [0, 0, 0]\n"),
            "f:1: --light-dir: the vector must not be zero (got '0,0,0')");
  EXPECT_EQ(error_of("light-color = \"1,2\"\n"), "f:1: --light-color: expects three numbers x,y,z (got '1,2')");
}

TEST_F(ConfigFile, BareDatesAndTimesPassAsWritten) {
  EXPECT_EQ(summary_of("lat = 48.85\n"
                       "[sequence]\n"
                       "date = 2024-06-21\n"
                       "from = 06:30\n"
                       "utc-offset = \"+02:00\"\n",
                       cmd_sequence, "sequence"),
            "lat=48.85@1, date=2024-06-21@3, from=06:30@4, utc-offset=+02:00@5");
  EXPECT_EQ(summary_of("[sun]\ntime = 2024-06-21T12:00+02:00\n", cmd_sun, "sun"),
            "time=2024-06-21T12:00+02:00@2");
}

TEST_F(ConfigFile, TablesApplyOnlyToTheirCommand) {
  const std::string toml = "exposure = 1\n"
                           "threads = 2\n"
                           "[relight]\n"
                           "ior = 1.7\n"
                           "[render]\n"
                           "tiles = 300\n"
                           "[segment]\n"
                           "tiles = 100\n"
                           "[sun]\n"
                           "lat = 10\n"
                           "[sequence]\n"
                           "fps = 24\n";
  EXPECT_EQ(summary_of(toml, cmd_relight, "relight"), "exposure=1@1, threads=2@2, ior=1.7@4");
  EXPECT_EQ(summary_of(toml, cmd_render, "render"), "exposure=1@1, threads=2@2, tiles=300@6");
  EXPECT_EQ(summary_of(toml, cmd_segment, "segment"), "threads=2@2, tiles=100@8");
  EXPECT_EQ(summary_of(toml, cmd_sun, "sun"), "lat=10@10");
  EXPECT_EQ(summary_of(toml, cmd_sequence, "sequence"), "exposure=1@1, threads=2@2, fps=24@12");
  // Whitespace around a table name is TOML; so is a quoted name and a comment after it.
  EXPECT_EQ(summary_of("[ \"relight\" ]  # mine\nior = 1.7\n"), "ior=1.7@2");
}

TEST_F(ConfigFile, TopLevelOptionsOfOtherCommandsAreSkipped) {
  // One file serves several commands: tiles is for segment and render, not relight, so it
  // is left out (and, being skipped, not checked).
  EXPECT_EQ(summary_of("tiles = 200\nior = 1.6\n"), "ior=1.6@2");
  EXPECT_EQ(summary_of("tiles = -5\n"), "");
  EXPECT_EQ(summary_of("tiles = 200\nior = 1.6\n", cmd_segment, "segment"), "tiles=200@1");
}

TEST_F(ConfigFile, OwnTableRejectsOptionsOfOtherCommands) {
  EXPECT_EQ(error_of("[relight]\ntiles = 100\n"),
            "f:2: 'tiles' is not an option of relight (it is for segment, render, sequence)");
  EXPECT_EQ(error_of("[sun]\nior = 1.5\n", cmd_sun, "sun"),
            "f:2: 'ior' is not an option of sun (it is for relight, render, sequence)");
}

TEST_F(ConfigFile, OtherCommandsTablesAreSkippedButKeysMustBeKnown) {
  EXPECT_EQ(summary_of("[sun]\nlat = 500\ntiles = 3\n[relight]\nior = 1.6\n"), "ior=1.6@5");
  EXPECT_EQ(error_of("[sun]\niorr = 1\n"), "f:2: unknown option 'iorr'");
  EXPECT_EQ(error_of("[segment]\nlat = 1\nlat = 2\n"), "f:3: 'lat' given twice (first on line 2)");
  EXPECT_EQ(error_of("[segment]\ntiles = abc\n"), "f:2: invalid value 'abc' (strings need quotes: \"abc\")")
      << "a skipped table is still TOML";
}

TEST_F(ConfigFile, UnknownTablesAreErrors) {
  EXPECT_EQ(error_of("[lighting]\n"),
            "f:1: unknown table [lighting] (tables are segment, relight, render, sequence, sun)");
  EXPECT_EQ(error_of("[relight.glass]\n"),
            "f:1: dotted table names are not supported (tables are segment, relight, render, sequence, sun)");
  EXPECT_EQ(error_of("[[relight]]\n"), "f:1: arrays of tables ([[...]]) are not supported");
  EXPECT_EQ(error_of("[relight]\nior = 1.6\n\n[relight]\n"), "f:4: table [relight] given twice (first on line 1)");
  EXPECT_EQ(error_of("[relight\n"), "f:1: expected ']' after the table name 'relight'");
  EXPECT_EQ(error_of("[relight] ior = 1\n"), "f:1: unexpected 'ior = 1' after the table name");
  EXPECT_EQ(error_of("[]\n"), "f:1: expected 'key = value', '[table]' or a comment, found ']'");
}

TEST_F(ConfigFile, UnknownKeysNameFileLineAndKey) {
  const auto r = read("ior = 1.5\n# next\niorr = 1.6\n");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::usage);
  EXPECT_EQ(r.error().subject, path + ":3");
  EXPECT_EQ(r.error().what(), path + ":3: unknown option 'iorr'");
  EXPECT_EQ(error_of("--ior = 1.5\n"), "f:1: unknown option '--ior' (write option names without the dashes)");
  EXPECT_EQ(error_of("\"\" = 1\n"), "f:1: unknown option ''");
  // Options of no command are still unknown at top level, whatever the command.
  EXPECT_EQ(error_of("colour = 1\n", cmd_sun, "sun"), "f:1: unknown option 'colour'");
}

TEST_F(ConfigFile, DuplicateKeysInOneScopeAreErrors) {
  EXPECT_EQ(error_of("ior = 1.5\nior = 1.6\n"), "f:2: 'ior' given twice (first on line 1)");
  EXPECT_EQ(error_of("ior = 1.5\n\"ior\" = 1.6\n"), "f:2: 'ior' given twice (first on line 1)")
      << "a quoted key is the same key";
  EXPECT_EQ(error_of("[relight]\nior = 1.5\nior = 1.6\n"), "f:3: 'ior' given twice (first on line 2)");
  // Top level and the command's table are two scopes: both come back, the table's last.
  EXPECT_EQ(summary_of("ior = 1.5\n[relight]\nior = 1.6\n"), "ior=1.5@1, ior=1.6@3");
}

TEST_F(ConfigFile, SyntaxErrorsNameTheLine) {
  const struct {
    const char* toml;
    const char* error;
  } cases[] = {
      {"ior 1.5", "expected '=' after 'ior'"},
      {"ior =", "expected a value"},
      {"ior = # nothing", "expected a value"},
      {"= 1.5", "expected 'key = value', '[table]' or a comment, found '= 1.5'"},
      {"ior = 1.5 2", "unexpected '2' after the value"},
      {"ior = 1.5,", "unexpected ',' after the value"},
      {"palette = cathedral", "invalid value 'cathedral' (strings need quotes: \"cathedral\")"},
      {"palette = \"open", "unterminated string (strings end on the line they start)"},
      {"palette = 'open", "unterminated string (strings end on the line they start)"},
      {"palette = \"\"\"x\"\"\"", "multi-line strings are not supported"},
      {"palette = '''x'''", "multi-line strings are not supported"},
      {"palette = \"a\\qb\"", "unknown escape '\\q' in a string"},
      {"palette = \"\\u12\"", "\\u needs 4 hexadecimal digits"},
      {"palette = \"\\uD800\"", "\\uD800 is not a Unicode scalar value"},
      {"palette = \"a\x01\"", "control characters in strings must be escaped"},
      {"light.dir = 1", "dotted keys are not supported ('light.dir = 1')"},
      {"ior = 0x10", "hexadecimal, octal and binary numbers are not supported (got '0x10')"},
      {"ior = 01.5", "invalid value '01.5' (strings need quotes: \"01.5\")"},
      {"ior = 1__5", "invalid value '1__5' (strings need quotes: \"1__5\")"},
      {"ior = 1.", "invalid value '1.' (strings need quotes: \"1.\")"},
      {"ior = {x = 1}", "inline tables are not supported"},
      {"ior = 1.5 = 2", "unexpected '= 2' after the value"},
  };
  // After a comment line, so that the line number is checked too.
  for (const auto& c : cases)
    EXPECT_EQ(error_of(std::string("# first\n") + c.toml + "\n"), std::string("f:2: ") + c.error) << c.toml;
}

TEST_F(ConfigFile, ValuesAreCheckedWithSetParam) {
  const auto r = read("ior = 0.5\n");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::usage);
  EXPECT_EQ(r.error().subject, path + ":1");
  EXPECT_EQ(r.error().what(), path + ":1: --ior: must be in [1, 4] (got '0.5')");
  EXPECT_EQ(error_of("tonemap = \"filmic\"\n"), "f:1: --tonemap: must be one of soft, none, reinhard, aces (got 'filmic')");
  EXPECT_EQ(error_of("exposure = \"a lot\"\n"), "f:1: --exposure: expects a number (got 'a lot')");
  EXPECT_EQ(error_of("[sequence]\nshard = \"5/4\"\n", cmd_sequence, "sequence"),
            "f:2: --shard: needs 0 <= K < N (got '5/4')");
  EXPECT_EQ(error_of("[sequence]\ndate = 2024-13-40\n", cmd_sequence, "sequence").rfind("f:2: --date: ", 0), 0u);
}

TEST_F(ConfigFile, EveryErrorIsOneLine) {
  // The offending text is quoted in messages; escaped newlines in it are folded.
  const std::string e = error_of("[sequence]\ndate = \"2024\\n06\\r\\n21\"\n", cmd_sequence, "sequence");
  EXPECT_EQ(e.rfind("f:2: --date: ", 0), 0u) << e;
  EXPECT_EQ(error_of("\"a\\nb\" = 1\n"), "f:1: unknown option 'a b'");
}

TEST_F(ConfigFile, FileErrorsAreInputErrorsNamingThePath) {
  auto input_error = [](const Result<std::vector<ConfigValue>>& r, const std::string& p) {
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().kind, ErrorKind::input);
    EXPECT_EQ(r.error().subject, p);
    EXPECT_EQ(r.error().what().find('\n'), std::string::npos);
  };
  const std::string missing = dir.file("missing.toml");
  input_error(read_config_file(missing, cmd_relight, "relight"), missing);
  EXPECT_EQ(read_config_file(missing, cmd_relight, "relight").error().message, "no such file");
  input_error(read_config_file(dir.path(), cmd_relight, "relight"), dir.path());

  // Exactly 1 MiB is read; one byte more is refused.
  const std::size_t mib = std::size_t(1) << 20;
  std::string big = "ior = 1.6\n";
  big += std::string(mib - big.size() - 1, '#') + "\n";
  ASSERT_EQ(big.size(), mib);
  EXPECT_EQ(summary_of(big), "ior=1.6@1");
  big.back() = '#';
  big += "\n";
  input_error(read(big), path);
}

// ---- every option through a file ------------------------------------------------------------

// A value for each option other than its default, valid for set_param.
std::string sample_text(const ParamDef& d) {
  static const std::map<std::string, std::string> checked_text = {
      {"date", "2024-06-21"}, {"from", "07:30"},       {"to", "19:45"},
      {"every", "15m"},       {"utc-offset", "+02:00"}, {"time", "2024-06-21T12:00+02:00"},
      {"tz", "Europe/Paris"},
      {"shard", "1/4"},
  };
  switch (d.type) {
  case ParamType::real: return format_number(d.bounded() ? d.lo + (d.hi - d.lo) * 0.37 : 1.25);
  case ParamType::integer:
    return std::to_string(d.bounded() ? static_cast<long long>(std::round(d.lo + (d.hi - d.lo) * 0.37)) : 7);
  case ParamType::vec3:
    // Non-zero, in the room, a colour; reflectances must stay within [0, 1].
    return d.check && d.check(*parse_vec3("0.25,0.5,2")) ? "0.25,0.5,0.75" : "0.25,0.5,2";
  case ParamType::choice: return d.choice_list().back();
  case ParamType::flag: return "true";
  case ParamType::text:
  case ParamType::path:
    if (!d.text_check) return "C:\\glass \"night\" \xC3\xA9.png";
    if (checked_text.count(d.name)) return checked_text.at(d.name);
    ADD_FAILURE() << "give --" << d.name << " a sample value";
    return "";
  }
  return "";
}

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// The option as a TOML value: typed (numbers bare, vectors as arrays) or as a string.
std::string toml_value(const ParamDef& d, const std::string& text, bool typed) {
  if (d.type == ParamType::flag) return text;
  if (!typed) return toml_string(text);
  switch (d.type) {
  case ParamType::real:
  case ParamType::integer: return text;
  case ParamType::vec3: {
    std::string a = "[";
    for (char c : text) a += c == ',' ? std::string(", ") : std::string(1, c);
    return a + "]";
  }
  default: return toml_string(text);
  }
}

// Every option but --config itself, which only the command line can give.
std::vector<ParamDef> file_options() {
  std::vector<ParamDef> out;
  for (const auto& d : param_table())
    if (std::string(d.name) != "config") out.push_back(d);
  return out;
}

TEST_F(ConfigFile, EveryOptionRoundTripsThroughAFile) {
  Params want = default_params();
  const std::vector<ParamDef> options = file_options();
  for (const auto& d : options) {
    const Status s = set_param(want, d, sample_text(d));
    ASSERT_TRUE(s.ok()) << s.error().what();
  }
  const struct {
    unsigned bit;
    const char* name;
  } commands[] = {{cmd_segment, "segment"}, {cmd_relight, "relight"}, {cmd_render, "render"},
                  {cmd_sequence, "sequence"}, {cmd_sun, "sun"}};

  for (const bool typed : {true, false}) {
    // Everything at top level: each command picks its own options.
    std::string top;
    for (const auto& d : options)
      top += std::string(d.name) + " = " + toml_value(d, *test::param_text(want, d), typed) + "\n";
    for (const auto& c : commands) {
      // And each command's options in its own table, after a table of another command.
      std::string own = "[" + std::string(c.bit == cmd_sun ? "segment" : "sun") + "]\n[" + c.name + "]\n";
      for (const auto& d : options)
        if (d.commands & c.bit) own += std::string(d.name) + " = " + toml_value(d, *test::param_text(want, d), typed) + "\n";

      for (const std::string& toml : {top, own}) {
        SCOPED_TRACE(std::string(c.name) + (typed ? ", typed" : ", as strings") + ":\n" + toml);
        const auto r = read(toml, c.bit, c.name);
        ASSERT_TRUE(r.ok()) << r.error().what();
        Params got = default_params();
        std::map<std::string, int> seen;
        for (const auto& v : *r) {
          ++seen[v.def->name];
          const Status s = set_param(got, *v.def, v.text);
          EXPECT_TRUE(s.ok()) << s.error().what();
        }
        for (const auto& d : options) {
          if (!(d.commands & c.bit)) {
            EXPECT_EQ(seen.count(d.name), 0u) << d.name << " is not an option of " << c.name;
            continue;
          }
          EXPECT_EQ(seen[d.name], 1) << d.name;
          EXPECT_EQ(test::param_text(got, d), test::param_text(want, d)) << d.name;
        }
      }
    }
  }
}

} // namespace
} // namespace vitrail
