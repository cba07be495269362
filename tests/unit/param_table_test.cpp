// The parameter table: defaults valid, ranges enforced with errors naming the option,
// vectors parsed (negative components too), and --json/metadata generated from it.
#include "support/param_text.hpp"
#include "params/param_table.hpp"

#include <gtest/gtest.h>

#include <set>

namespace vitrail {
namespace {

TEST(ParamTable, NamesAreUniqueAndEveryEntryIsComplete) {
  std::set<std::string> names;
  for (const auto& d : param_table()) {
    EXPECT_TRUE(names.insert(d.name).second) << "duplicate --" << d.name;
    EXPECT_NE(d.commands, 0u) << d.name;
    EXPECT_TRUE(d.help && *d.help) << d.name;
    EXPECT_TRUE(d.group && *d.group) << d.name;
    if (d.type == ParamType::choice) {
      EXPECT_FALSE(d.choice_list().empty()) << d.name;
    }
  }
}

TEST(ParamTable, DefaultsValid) {
  // Every default passes its own validation (default_params() applies them the same way).
  for (const auto& d : param_table()) {
    if (!d.default_text) continue;
    Params p;
    const Status s = set_param(p, d, d.default_text);
    EXPECT_TRUE(s.ok()) << d.name << ": " << (s.ok() ? "" : s.error().what());
  }
  const Params p = default_params();
  EXPECT_DOUBLE_EQ(p.model.ior, 1.5);
  EXPECT_DOUBLE_EQ(p.model.highlight_exponent, 20);
  EXPECT_DOUBLE_EQ(p.output.exposure, 0);
  EXPECT_EQ(p.model.model, "paper");
  EXPECT_EQ(p.run.backend, "auto");
  EXPECT_EQ(p.output.tonemap, "soft") << "luminous at defaults (issue 11): a knee, not a clip";
  EXPECT_FALSE(p.model.ref_thickness_mm.has_value()) << "from the map's header unless given";
}

TEST(ParamTable, OutOfRangeValuesNameTheOption) {
  const struct { const char* name; const char* value; } bad[] = {
      {"ior", "0.99"},          {"ior", "abc"},           {"highlight-exponent", "-1"},
      {"ref-thickness", "-2"},  {"ref-thickness", "0"},   {"window-width", "0"},
      {"light-intensity", "-1"}, {"exposure", "nan"},      {"threads", "-1"},
      {"threads", "1.5"},       {"max-pixels", "0"},      {"tonemap", "filmic-ish"},
      {"light-dir", "0,0,0"},   {"light-dir", "1,2"},     {"light-dir", "1,2,3,4"},
      {"eye", "0,0,-1"},        {"eye", "0,0,0"},         {"view-dir", "0,1,0"},
      {"light-color", "-1,1,1"}, {"light-pos", "1,1,0"},   {"lead-threshold", "1.5"},
      {"quality", "0"},         {"bit-depth", "12"},      {"seed", "0x10"},
      {"ior", " 1.5"},          {"ior", "1.5 "},          {"exposure", "infinity"},
      {"light-dir", "1,0x1,-1"}, {"tiles", "1e"},        {"threads", " 2"},
  };
  for (const auto& b : bad) {
    const ParamDef* d = find_param(b.name);
    ASSERT_NE(d, nullptr) << b.name;
    Params p = default_params();
    const Status s = set_param(p, *d, b.value);
    ASSERT_FALSE(s.ok()) << "--" << b.name << " " << b.value << " was accepted";
    EXPECT_EQ(s.error().kind, ErrorKind::usage);
    EXPECT_EQ(s.error().subject, std::string("--") + b.name);
    EXPECT_NE(s.error().what().find(b.value), std::string::npos) << s.error().what();
  }
}

TEST(ParamTable, VectorsParseWithNegativeComponents) {
  Params p = default_params();
  ASSERT_TRUE(set_param(p, *find_param("light-dir"), "-0.3,0.5,-0.8").ok());
  ASSERT_TRUE(p.light.dir.has_value());
  EXPECT_DOUBLE_EQ(p.light.dir->x, -0.3);
  EXPECT_DOUBLE_EQ(p.light.dir->y, 0.5);
  EXPECT_DOUBLE_EQ(p.light.dir->z, -0.8);
  EXPECT_FALSE(parse_vec3("1,,2").has_value());
  EXPECT_FALSE(parse_vec3(" 1,2,3x").has_value());
  EXPECT_TRUE(parse_vec3("1e-3,-2.5E2,+3").has_value());
}

TEST(ParamTable, TextRoundTripsThroughSetParam) {
  Params p = default_params();
  ASSERT_TRUE(set_param(p, *find_param("eye"), "0.25,-0.5,2").ok());
  ASSERT_TRUE(set_param(p, *find_param("ior"), "1.33").ok());
  for (const auto& d : param_table()) {
    const auto text = test::param_text(p, d);
    if (!text) continue;
    Params q = default_params();
    ASSERT_TRUE(set_param(q, d, *text).ok()) << d.name << " " << *text;
    EXPECT_EQ(test::param_text(q, d), text) << d.name;
  }
}

TEST(ParamTable, JsonListsTheCommandsParametersOnly) {
  Params p = default_params();
  ASSERT_TRUE(set_param(p, *find_param("ior"), "1.6").ok());
  const Json j = params_json(p, cmd_relight);
  const std::string s = j.dump();
  EXPECT_NE(s.find("\"ior\":1.6"), std::string::npos) << s;
  EXPECT_EQ(s.find("\"quiet\""), std::string::npos) << "flags that steer the program are not parameters";
  EXPECT_EQ(s.find("\"eye\""), std::string::npos) << "unset optionals are omitted";
}

TEST(ParamTable, HelpShowsDefaultAndRange) {
  const std::string h = help_text(*find_param("ior"));
  EXPECT_NE(h.find("default 1.5"), std::string::npos) << h;
  EXPECT_NE(h.find("[1, 4]"), std::string::npos) << h;
  const std::string t = help_text(*find_param("tonemap"));
  EXPECT_NE(t.find("soft|none|reinhard|aces"), std::string::npos) << t;
}

} // namespace
} // namespace vitrail
