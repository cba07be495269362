#include "support/param_text.hpp"

#include <variant>

namespace vitrail::test {
namespace {

template <class... F> struct overloaded : F... { using F::operator()...; };
template <class... F> overloaded(F...) -> overloaded<F...>;

} // namespace

std::optional<std::string> param_text(const Params& params, const ParamDef& def) {
  Params& p = const_cast<Params&>(params); // accessors only read here
  auto vec = [](const Vec3& v) {
    return format_number(v.x) + "," + format_number(v.y) + "," + format_number(v.z);
  };
  return std::visit(
      overloaded{
          [&](double& (*f)(Params&)) -> std::optional<std::string> { return format_number(f(p)); },
          [&](std::optional<double>& (*f)(Params&)) -> std::optional<std::string> {
            if (!f(p)) return std::nullopt;
            return format_number(*f(p));
          },
          [&](std::int64_t& (*f)(Params&)) -> std::optional<std::string> {
            return std::to_string(f(p));
          },
          [&](Vec3& (*f)(Params&)) -> std::optional<std::string> { return vec(f(p)); },
          [&](std::optional<Vec3>& (*f)(Params&)) -> std::optional<std::string> {
            if (!f(p)) return std::nullopt;
            return vec(*f(p));
          },
          [&](std::string& (*f)(Params&)) -> std::optional<std::string> {
            if (f(p).empty()) return std::nullopt;
            return f(p);
          },
          [&](bool& (*f)(Params&)) -> std::optional<std::string> {
            return std::string(f(p) ? "true" : "false");
          },
      },
      def.at);
}

} // namespace vitrail::test
