// The TOML subset of --config files (see config_file.hpp), parsed line by line: every
// construct we accept fits on one line, which keeps the parser small and the line numbers
// in errors exact.
#include "params/config_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <map>
#include <regex>
#include <string_view>
#include <sys/stat.h>
#include <utility>

namespace vitrail {
namespace {

constexpr std::size_t max_config_bytes = std::size_t(1) << 20;

// The tables a file may hold: one per command.
struct Table {
  const char* name;
  unsigned command;
};
constexpr Table tables[] = {{"segment", cmd_segment},
                            {"relight", cmd_relight},
                            {"render", cmd_render},
                            {"sequence", cmd_sequence},
                            {"sun", cmd_sun}};
constexpr int top_level = -1; // scope of the keys before any table

std::string table_names() {
  std::string s;
  for (const auto& t : tables) s += (s.empty() ? "" : ", ") + std::string(t.name);
  return s;
}

std::string command_names(unsigned bits) {
  std::string s;
  for (const auto& t : tables)
    if (bits & t.command) s += (s.empty() ? "" : ", ") + std::string(t.name);
  return s;
}

// A syntax or value error on one line; the caller adds "FILE:LINE".  Messages go through
// one_line because they quote the user's text, which may hold escaped newlines.
Error fail(std::string message) { return Error::usage("", one_line(std::move(message))); }

// A value as written, before it is matched to an option.
struct Value {
  enum class Kind { string, number, boolean, datetime, nonfinite, array };
  Kind kind = Kind::string;
  std::string text;         // a string's contents; a literal as written (numbers without '_')
  std::vector<Value> items; // an array's elements (numbers only)
};

bool is_bare_key_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
         c == '_';
}

void append_utf8(std::string& out, unsigned long cp) {
  auto byte = [&](unsigned long b) { out.push_back(static_cast<char>(b)); };
  if (cp < 0x80) {
    byte(cp);
  } else if (cp < 0x800) {
    byte(0xC0 | (cp >> 6));
    byte(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    byte(0xE0 | (cp >> 12));
    byte(0x80 | ((cp >> 6) & 0x3F));
    byte(0x80 | (cp & 0x3F));
  } else {
    byte(0xF0 | (cp >> 18));
    byte(0x80 | ((cp >> 12) & 0x3F));
    byte(0x80 | ((cp >> 6) & 0x3F));
    byte(0x80 | (cp & 0x3F));
  }
}

// A cursor over one line of the file.
class Line {
public:
  explicit Line(std::string_view text) : s_(text) {}

  void skip_space() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) ++i_;
  }
  bool done() const { return i_ >= s_.size() || s_[i_] == '#'; }
  char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  bool eat(char c) {
    if (i_ >= s_.size() || s_[i_] != c) return false;
    ++i_;
    return true;
  }
  bool starts(std::string_view p) const { return s_.substr(i_, p.size()) == p; }
  std::string rest() const { return std::string(s_.substr(i_)); }

  // Nothing but a comment may follow.
  Status expect_end(const char* after) {
    skip_space();
    if (done()) return {};
    return fail(std::string("unexpected '") + rest() + "' after " + after);
  }

  // A bare or quoted key (or table name).
  Result<std::string> key() {
    if (peek() == '"' || peek() == '\'') {
      if (starts("\"\"\"") || starts("'''")) return fail("a key cannot be a multi-line string");
      return peek() == '"' ? basic_string() : literal_string();
    }
    const std::size_t start = i_;
    while (i_ < s_.size() && is_bare_key_char(s_[i_])) ++i_;
    if (i_ == start) {
      if (done()) return fail("expected a key");
      return fail("expected 'key = value', '[table]' or a comment, found '" + rest() + "'");
    }
    return std::string(s_.substr(start, i_ - start));
  }

  Result<Value> value() {
    const char c = peek();
    if (c == '"' || c == '\'') {
      if (starts("\"\"\"") || starts("'''")) return fail("multi-line strings are not supported");
      auto s = c == '"' ? basic_string() : literal_string();
      if (!s) return s.error();
      return Value{Value::Kind::string, std::move(*s), {}};
    }
    if (c == '[') return array();
    if (c == '{') return fail("inline tables are not supported");
    return bare_value();
  }

private:
  // Control characters other than tab must be escaped in TOML strings.
  static bool is_control(char c) {
    const auto u = static_cast<unsigned char>(c);
    return (u < 0x20 && c != '\t') || u == 0x7F;
  }

  Result<std::string> literal_string() {
    ++i_; // '
    std::string out;
    for (; i_ < s_.size(); ++i_) {
      if (s_[i_] == '\'') {
        ++i_;
        return out;
      }
      if (is_control(s_[i_])) return fail("control characters are not allowed in strings");
      out.push_back(s_[i_]);
    }
    return fail("unterminated string (strings end on the line they start)");
  }

  Result<std::string> basic_string() {
    ++i_; // "
    std::string out;
    while (i_ < s_.size()) {
      const char c = s_[i_++];
      if (c == '"') return out;
      if (is_control(c)) return fail("control characters in strings must be escaped");
      if (c != '\\') {
        out.push_back(c);
        continue;
      }
      if (i_ >= s_.size()) break;
      const char e = s_[i_++];
      switch (e) {
      case '"': out.push_back('"'); break;
      case '\\': out.push_back('\\'); break;
      case 'n': out.push_back('\n'); break;
      case 't': out.push_back('\t'); break;
      case 'r': out.push_back('\r'); break;
      case 'b': out.push_back('\b'); break;
      case 'f': out.push_back('\f'); break;
      case 'u':
      case 'U': {
        const std::size_t n = e == 'u' ? 4 : 8;
        const std::string hex(s_.substr(i_, n));
        if (hex.size() != n || hex.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
          return fail(std::string("\\") + e + " needs " + std::to_string(n) + " hexadecimal digits");
        const unsigned long cp = std::strtoul(hex.c_str(), nullptr, 16);
        if ((cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF)
          return fail("\\" + std::string(1, e) + hex + " is not a Unicode scalar value");
        append_utf8(out, cp);
        i_ += n;
        break;
      }
      default: return fail(std::string("unknown escape '\\") + e + "' in a string");
      }
    }
    return fail("unterminated string (strings end on the line they start)");
  }

  Result<Value> array() {
    ++i_; // [
    Value v{Value::Kind::array, {}, {}};
    for (;;) {
      skip_space();
      if (eat(']')) return v;
      if (done()) return fail("unterminated array (arrays end on the line they start)");
      if (peek() == '[') return fail("nested arrays are not supported");
      auto item = value();
      if (!item) return item.error();
      v.items.push_back(std::move(*item));
      skip_space();
      if (eat(']')) return v;
      if (!eat(',')) {
        if (done()) return fail("unterminated array (arrays end on the line they start)");
        return fail("expected ',' or ']' in an array, found '" + rest() + "'");
      }
    }
  }

  // Numbers, booleans, dates and times: a token up to a space, comment, ',' or ']'.
  Result<Value> bare_value() {
    const std::size_t start = i_;
    while (i_ < s_.size() && std::string_view(" \t#,]").find(s_[i_]) == std::string_view::npos) ++i_;
    const std::string t(s_.substr(start, i_ - start));
    if (t.empty()) return fail("expected a value");
    if (t == "true" || t == "false") return Value{Value::Kind::boolean, t, {}};
    if (t == "inf" || t == "+inf" || t == "-inf" || t == "nan" || t == "+nan" || t == "-nan")
      return Value{Value::Kind::nonfinite, t, {}};
    // TOML's decimal numbers: no leading zeros, '_' only between digits.
    static const std::regex number(
        R"([+-]?(0|[1-9](_?[0-9])*)(\.[0-9](_?[0-9])*)?([eE][+-]?[0-9](_?[0-9])*)?)");
    if (std::regex_match(t, number)) {
      std::string digits;
      for (char ch : t)
        if (ch != '_') digits.push_back(ch);
      return Value{Value::Kind::number, digits, {}};
    }
    if (t.size() > 2 && t[0] == '0' && (t[1] == 'x' || t[1] == 'o' || t[1] == 'b'))
      return fail("hexadecimal, octal and binary numbers are not supported (got '" + t + "')");
    static const std::regex datetime(
        R"(\d{4}-\d{2}-\d{2}([Tt]\d{2}:\d{2}(:\d{2}(\.\d+)?)?([Zz]|[+-]\d{2}:\d{2})?)?)"
        R"(|\d{2}:\d{2}(:\d{2}(\.\d+)?)?)");
    if (std::regex_match(t, datetime)) return Value{Value::Kind::datetime, t, {}};
    return fail("invalid value '" + t + "' (strings need quotes: \"" + t + "\")");
  }

  std::string_view s_;
  std::size_t i_ = 0;
};

const char* expected_kind(const ParamDef& def) {
  switch (def.type) {
  case ParamType::real: return "a number";
  case ParamType::integer: return "an integer";
  case ParamType::vec3: return "three numbers, [x, y, z] or \"x,y,z\"";
  case ParamType::choice: return "a string";
  case ParamType::text:
  case ParamType::path: return "a string";
  case ParamType::flag: return "true or false";
  }
  return "a value";
}

// The value as the text set_param takes for `def`, or why this kind of value cannot be.
Result<std::string> option_text(const ParamDef& def, const Value& v) {
  const std::string opt = std::string("--") + def.name + ": ";
  auto finite = [&](const Value& x) { return fail(opt + "must be a finite number (got '" + x.text + "')"); };
  switch (v.kind) {
  case Value::Kind::nonfinite: return finite(v);
  case Value::Kind::boolean:
    if (def.type == ParamType::flag) return v.text;
    return fail(opt + "expects " + expected_kind(def) + ", not a boolean (got " + v.text + ")");
  case Value::Kind::array: {
    if (def.type != ParamType::vec3)
      return fail(opt + "expects " + expected_kind(def) + ", not an array");
    std::string text;
    for (const auto& item : v.items) {
      if (item.kind == Value::Kind::nonfinite) return finite(item);
      if (item.kind != Value::Kind::number) return fail(opt + "expects an array of three numbers");
      text += (text.empty() ? "" : ",") + item.text;
    }
    if (v.items.size() != 3)
      return fail(opt + "expects an array of three numbers (got " + std::to_string(v.items.size()) + ")");
    return text;
  }
  default:
    // A flag's value is a boolean, not "1" or "yes": the file says what it means.
    if (def.type == ParamType::flag)
      return fail(opt + "expects true or false" +
                  (v.kind == Value::Kind::string ? std::string(", not a string") : " (got '" + v.text + "')"));
    return v.text;
  }
}

Result<std::string> read_text(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return Error::input(path, errno == ENOENT ? "no such file" : std::string("cannot read: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) return Error::input(path, "is a folder, not a config file");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return Error::input(path, std::string("cannot read: ") + std::strerror(errno));
  // Read one byte past the limit rather than trust st_size: a pipe reports 0.
  std::string text;
  char buf[65536];
  std::size_t n = 0;
  while (text.size() <= max_config_bytes && (n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) return Error::input(path, "cannot read the file");
  if (text.size() > max_config_bytes) return Error::input(path, "is over 1 MiB: not a config file");
  return text;
}

} // namespace

Result<std::vector<ConfigValue>> read_config_file(const std::string& path, unsigned command_bit,
                                                  const std::string& command_name) {
  auto text = read_text(path);
  if (!text) return text.error();
  std::string_view rest(*text);
  if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);

  std::vector<ConfigValue> out;
  int scope = top_level;                               // index into tables[], or top_level
  std::map<int, int> table_line;                       // table -> line of its header
  std::map<std::pair<int, std::string>, int> key_line; // (scope, key) -> line it was set on
  Params scratch = default_params();                   // set_param checks values into it

  for (int line_no = 1; !rest.empty(); ++line_no) {
    const std::size_t eol = rest.find('\n');
    std::string_view raw = rest.substr(0, eol);
    rest = eol == std::string_view::npos ? std::string_view() : rest.substr(eol + 1);
    if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);

    const std::string where = path + ":" + std::to_string(line_no);
    auto at_line = [&](const Error& e) { return Error::usage(where, e.message); };
    auto error = [&](std::string message) { return Error::usage(where, one_line(std::move(message))); };

    Line line(raw);
    line.skip_space();
    if (line.done()) continue;

    if (line.eat('[')) {
      if (line.peek() == '[') return error("arrays of tables ([[...]]) are not supported");
      line.skip_space();
      auto name = line.key();
      if (!name) return at_line(name.error());
      line.skip_space();
      if (line.peek() == '.') return error("dotted table names are not supported (tables are " + table_names() + ")");
      if (!line.eat(']')) return error("expected ']' after the table name '" + *name + "'");
      if (const Status s = line.expect_end("the table name"); !s) return at_line(s.error());
      scope = top_level;
      for (int k = 0; k < static_cast<int>(std::size(tables)); ++k)
        if (*name == tables[k].name) scope = k;
      if (scope == top_level) return error("unknown table [" + *name + "] (tables are " + table_names() + ")");
      if (const auto [it, fresh] = table_line.emplace(scope, line_no); !fresh)
        return error("table [" + *name + "] given twice (first on line " + std::to_string(it->second) + ")");
      continue;
    }

    auto key = line.key();
    if (!key) return at_line(key.error());
    line.skip_space();
    if (line.peek() == '.') return error("dotted keys are not supported ('" + *key + line.rest() + "')");
    if (!line.eat('=')) return error("expected '=' after '" + *key + "'");
    line.skip_space();
    auto value = line.value();
    if (!value) return at_line(value.error());
    if (const Status s = line.expect_end("the value"); !s) return at_line(s.error());

    const ParamDef* def = find_param(*key);
    if (!def) {
      const bool dashes = !key->empty() && key->front() == '-';
      return error("unknown option '" + *key + "'" + (dashes ? " (write option names without the dashes)" : ""));
    }
    // A config file naming another one would make the order of application unclear.
    if (*key == "config") return error("'config' cannot be set in a config file");
    if (const auto [it, fresh] = key_line.emplace(std::make_pair(scope, *key), line_no); !fresh)
      return error("'" + *key + "' given twice (first on line " + std::to_string(it->second) + ")");

    // Which values apply: top-level ones for every command that takes them, a table's only
    // to its command.  Another command's table is not checked beyond its key names.
    const bool own_table = scope != top_level && (tables[scope].command & command_bit) != 0;
    if (own_table && !(def->commands & command_bit))
      return error("'" + *key + "' is not an option of " + command_name + " (it is for " +
                   command_names(def->commands) + ")");
    const bool applies = own_table || (scope == top_level && (def->commands & command_bit) != 0);
    if (!applies) continue;

    auto option = option_text(*def, *value);
    if (!option) return at_line(option.error());
    if (const Status s = set_param(scratch, *def, *option); !s) return error(s.error().what());
    out.push_back({def, std::move(*option), line_no});
  }
  return out;
}

} // namespace vitrail
