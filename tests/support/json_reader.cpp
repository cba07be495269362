#include "support/json_reader.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace vitrail::test {
namespace {

class Parser {
public:
  explicit Parser(const std::string& s) : s_(s) {}

  bool value(JsonValue& v) {
    space();
    if (i_ >= s_.size()) return fail("unexpected end");
    const char c = s_[i_];
    if (c == '{') return object(v);
    if (c == '[') return array(v);
    if (c == '"') {
      v.kind = JsonValue::Kind::string;
      return string(v.string);
    }
    if (literal("true")) return v.kind = JsonValue::Kind::boolean, v.boolean = true, true;
    if (literal("false")) return v.kind = JsonValue::Kind::boolean, v.boolean = false, true;
    if (literal("null")) return v.kind = JsonValue::Kind::null, true;
    return number(v);
  }
  bool at_end() {
    space();
    return i_ == s_.size();
  }
  std::string error() const { return error_ + " at offset " + std::to_string(i_); }

private:
  bool fail(const std::string& why) {
    if (error_.empty()) error_ = why;
    return false;
  }
  void space() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
  }
  bool literal(const char* word) {
    const std::string w(word);
    if (s_.compare(i_, w.size(), w) != 0) return false;
    i_ += w.size();
    return true;
  }
  bool number(JsonValue& v) {
    // The JSON grammar: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
    const std::size_t start = i_;
    if (i_ < s_.size() && s_[i_] == '-') ++i_;
    auto digits = [&] {
      const std::size_t d = i_;
      while (i_ < s_.size() && s_[i_] >= '0' && s_[i_] <= '9') ++i_;
      return i_ - d;
    };
    if (i_ < s_.size() && s_[i_] == '0') ++i_;
    else if (!digits()) return fail("not a value");
    if (i_ < s_.size() && s_[i_] == '.') {
      ++i_;
      if (!digits()) return fail("digits expected after '.'");
    }
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
      ++i_;
      if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) ++i_;
      if (!digits()) return fail("digits expected in the exponent");
    }
    v.kind = JsonValue::Kind::number;
    v.number = std::strtod(s_.substr(start, i_ - start).c_str(), nullptr);
    return true;
  }
  bool string(std::string& out) {
    ++i_; // "
    while (i_ < s_.size() && s_[i_] != '"') {
      char c = s_[i_++];
      if (static_cast<unsigned char>(c) < 0x20) return fail("control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (i_ >= s_.size()) return fail("unterminated escape");
      c = s_[i_++];
      switch (c) {
      case '"': out += '"'; break;
      case '\\': out += '\\'; break;
      case '/': out += '/'; break;
      case 'b': out += '\b'; break;
      case 'f': out += '\f'; break;
      case 'n': out += '\n'; break;
      case 'r': out += '\r'; break;
      case 't': out += '\t'; break;
      case 'u': {
        if (i_ + 4 > s_.size()) return fail("short \\u escape");
        const unsigned cp = static_cast<unsigned>(std::strtoul(s_.substr(i_, 4).c_str(), nullptr, 16));
        i_ += 4;
        // UTF-8 (surrogate pairs are kept as two code points: the tests only compare ASCII).
        if (cp < 0x80) out += static_cast<char>(cp);
        else if (cp < 0x800) out += static_cast<char>(0xC0 | (cp >> 6)), out += static_cast<char>(0x80 | (cp & 0x3F));
        else
          out += static_cast<char>(0xE0 | (cp >> 12)), out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F)),
              out += static_cast<char>(0x80 | (cp & 0x3F));
        break;
      }
      default: return fail("bad escape");
      }
    }
    if (i_ >= s_.size()) return fail("unterminated string");
    ++i_;
    return true;
  }
  bool array(JsonValue& v) {
    v.kind = JsonValue::Kind::array;
    ++i_;
    space();
    if (i_ < s_.size() && s_[i_] == ']') return ++i_, true;
    for (;;) {
      JsonValue item;
      if (!value(item)) return false;
      v.items.push_back(std::move(item));
      space();
      if (i_ < s_.size() && s_[i_] == ',') {
        ++i_;
        continue;
      }
      if (i_ < s_.size() && s_[i_] == ']') return ++i_, true;
      return fail("',' or ']' expected");
    }
  }
  bool object(JsonValue& v) {
    v.kind = JsonValue::Kind::object;
    ++i_;
    space();
    if (i_ < s_.size() && s_[i_] == '}') return ++i_, true;
    for (;;) {
      space();
      if (i_ >= s_.size() || s_[i_] != '"') return fail("a key expected");
      std::string key;
      if (!string(key)) return false;
      space();
      if (i_ >= s_.size() || s_[i_] != ':') return fail("':' expected");
      ++i_;
      JsonValue item;
      if (!value(item)) return false;
      v.members.emplace_back(std::move(key), std::move(item));
      space();
      if (i_ < s_.size() && s_[i_] == ',') {
        ++i_;
        continue;
      }
      if (i_ < s_.size() && s_[i_] == '}') return ++i_, true;
      return fail("',' or '}' expected");
    }
  }

  const std::string& s_;
  std::size_t i_ = 0;
  std::string error_;
};

} // namespace

const JsonValue* JsonValue::at(const std::string& path) const {
  const JsonValue* v = this;
  std::size_t start = 0;
  while (v && start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    const JsonValue* next = nullptr;
    if (v->kind == Kind::object)
      for (const auto& [k, m] : v->members)
        if (k == key) next = &m;
    v = next;
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return v;
}

double JsonValue::num(const std::string& path) const {
  const JsonValue* v = at(path);
  return v && v->kind == Kind::number ? v->number : NAN;
}

std::vector<double> JsonValue::nums(const std::string& path) const {
  std::vector<double> out;
  const JsonValue* v = at(path);
  if (v && v->kind == Kind::array)
    for (const auto& i : v->items) out.push_back(i.kind == Kind::number ? i.number : NAN);
  return out;
}

std::string JsonValue::str(const std::string& path) const {
  const JsonValue* v = at(path);
  return v && v->kind == Kind::string ? v->string : "";
}

std::optional<JsonValue> parse_json(const std::string& text, std::string* error) {
  Parser p(text);
  JsonValue v;
  if (!p.value(v)) {
    if (error) *error = p.error();
    return std::nullopt;
  }
  if (!p.at_end()) {
    if (error) *error = "text after the value";
    return std::nullopt;
  }
  return v;
}

std::optional<std::vector<JsonValue>> parse_json_lines(const std::string& text, std::string* error) {
  std::vector<JsonValue> out;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    std::string why;
    auto v = parse_json(line, &why);
    if (!v || v->kind != JsonValue::Kind::object) {
      if (error) *error = "line " + std::to_string(n) + " is not one JSON object: " + (v ? "not an object" : why);
      return std::nullopt;
    }
    out.push_back(std::move(*v));
  }
  return out;
}

} // namespace vitrail::test
