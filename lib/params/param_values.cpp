// The parameter table's values as text: parsing what the user typed (plain decimals,
// integers, vectors), validating it against the table's range and checks, and storing it.
#include "params/param_detail.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <variant>

namespace vitrail {
namespace param_detail {

std::string range_text(const ParamDef& def) {
  return "[" + format_number(def.lo) + ", " + format_number(def.hi) + "]";
}

} // namespace param_detail

namespace {

using param_detail::overloaded;
using param_detail::range_text;

// A plain decimal number: [+-] digits [. digits] [e [+-] digits].  strtod alone would also
// take leading spaces, hexadecimal ("0x10") and "infinity", none of which a user means.
bool is_decimal(std::string_view s) {
  std::size_t i = 0, digits = 0;
  auto skip_digits = [&] {
    std::size_t n = 0;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i, ++n;
    return n;
  };
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  digits += skip_digits();
  if (i < s.size() && s[i] == '.') {
    ++i;
    digits += skip_digits();
  }
  if (digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (skip_digits() == 0) return false;
  }
  return i == s.size();
}

std::optional<double> parse_real(std::string_view text) {
  std::string s(text);
  if (s.empty() || !is_decimal(s)) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<std::int64_t> parse_integer(std::string_view text) {
  std::string s(text);
  if (s.empty() || !is_decimal(s)) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (end == s.c_str() + s.size() && errno != ERANGE) return v;
  // Accept integral values written in exponent form (1e8): convenient for pixel counts.
  const auto d = parse_real(text);
  if (d && std::floor(*d) == *d && std::fabs(*d) < 9e18) return static_cast<std::int64_t>(*d);
  return std::nullopt;
}

} // namespace

std::string format_number(double v) {
  char buf[32];
  // Whole numbers in full (a seed range reads [0, 4294967295], not 4.2949673e+09).
  if (std::floor(v) == v && std::fabs(v) < 1e15) std::snprintf(buf, sizeof buf, "%.0f", v);
  else std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string format_for_people(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string out = buf;
  if (out.find('.') != std::string::npos) {
    while (out.back() == '0') out.pop_back();
    if (out.back() == '.') out.pop_back();
  }
  return out;
}

std::optional<Vec3> parse_vec3(std::string_view text) {
  Vec3 v;
  double* out[3] = {&v.x, &v.y, &v.z};
  std::size_t start = 0;
  for (int k = 0; k < 3; ++k) {
    const std::size_t comma = text.find(',', start);
    const bool last = k == 2;
    if (last != (comma == std::string_view::npos)) return std::nullopt;
    const auto part = text.substr(start, last ? std::string_view::npos : comma - start);
    const auto d = parse_real(part);
    if (!d) return std::nullopt;
    *out[k] = *d;
    start = comma + 1;
  }
  return v;
}

Status set_param(Params& params, const ParamDef& def, std::string_view text) {
  const std::string opt = std::string("--") + def.name;
  auto bad = [&](const std::string& why) {
    return Error::usage(opt, why + " (got '" + std::string(text) + "')");
  };
  auto check_range = [&](double v) -> std::optional<Error> {
    if (def.real_check) {
      const std::string why = def.real_check(v);
      if (!why.empty()) return bad("must be in " + range_text(def) + ": it " + why);
    }
    if (def.bounded() && (v < def.lo || v > def.hi))
      return bad("must be in " + range_text(def));
    return std::nullopt;
  };

  std::optional<Error> err;
  std::visit(
      overloaded{
          [&](double& (*f)(Params&)) {
            const auto v = parse_real(text);
            if (!v) return void(err = bad("expects a number"));
            if ((err = check_range(*v))) return;
            f(params) = *v;
          },
          [&](std::optional<double>& (*f)(Params&)) {
            const auto v = parse_real(text);
            if (!v) return void(err = bad("expects a number"));
            if ((err = check_range(*v))) return;
            f(params) = *v;
          },
          [&](std::int64_t& (*f)(Params&)) {
            const auto v = parse_integer(text);
            if (!v) return void(err = bad("expects an integer"));
            if ((err = check_range(static_cast<double>(*v)))) return;
            f(params) = *v;
          },
          [&](Vec3& (*f)(Params&)) {
            const auto v = parse_vec3(text);
            if (!v) return void(err = bad("expects three numbers x,y,z"));
            if (def.check)
              if (const char* why = def.check(*v)) return void(err = bad(why));
            f(params) = *v;
          },
          [&](std::optional<Vec3>& (*f)(Params&)) {
            const auto v = parse_vec3(text);
            if (!v) return void(err = bad("expects three numbers x,y,z"));
            if (def.check)
              if (const char* why = def.check(*v)) return void(err = bad(why));
            f(params) = *v;
          },
          [&](std::string& (*f)(Params&)) {
            if (def.type == ParamType::text || def.type == ParamType::path) {
              if (text.empty()) return void(err = bad("expects a value"));
              if (def.text_check) {
                const std::string why = def.text_check(std::string(text));
                // A parser's own message may already quote the value: quote it once.
                if (!why.empty())
                  return void(err = why.find("(got '") != std::string::npos ? Error::usage(opt, why) : bad(why));
              }
              return void(f(params) = std::string(text));
            }
            const auto list = def.choice_list();
            for (const auto& c : list)
              if (text == c) return void(f(params) = c);
            std::string all;
            for (const auto& c : list) all += (all.empty() ? "" : ", ") + c;
            err = bad("must be one of " + all);
          },
          [&](bool& (*f)(Params&)) {
            if (text == "true" || text == "1" || text.empty()) f(params) = true;
            else if (text == "false" || text == "0") f(params) = false;
            else err = bad("expects true or false");
          },
      },
      def.at);
  if (err) return *err;
  return {};
}

} // namespace vitrail
