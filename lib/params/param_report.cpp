// What the parameter table says about itself and about a run: --help's text for each
// option, and the values as JSON (for --json and every output's metadata).
#include "params/param_detail.hpp"

#include <variant>

namespace vitrail {

using param_detail::overloaded;
using param_detail::range_text;

Json param_json(const Params& params, const ParamDef& def) {
  Params& p = const_cast<Params&>(params); // accessors only read here
  return std::visit(
      overloaded{
          [&](double& (*f)(Params&)) -> Json { return f(p); },
          [&](std::optional<double>& (*f)(Params&)) -> Json {
            return f(p) ? Json(*f(p)) : Json();
          },
          [&](std::int64_t& (*f)(Params&)) -> Json { return static_cast<long long>(f(p)); },
          [&](Vec3& (*f)(Params&)) -> Json {
            const Vec3 v = f(p);
            return Json::vec3(v.x, v.y, v.z);
          },
          [&](std::optional<Vec3>& (*f)(Params&)) -> Json {
            if (!f(p)) return Json();
            return Json::vec3(f(p)->x, f(p)->y, f(p)->z);
          },
          [&](std::string& (*f)(Params&)) -> Json {
            return f(p).empty() ? Json() : Json(f(p));
          },
          [&](bool& (*f)(Params&)) -> Json { return f(p); },
      },
      def.at);
}

void reset_param(Params& params, const ParamDef& def) {
  Params defaults = default_params();
  std::visit([&](auto f) { f(params) = f(defaults); }, def.at);
}

std::string help_text(const ParamDef& def) {
  std::string h = def.help;
  if (def.type == ParamType::choice) {
    std::string all;
    for (const auto& c : def.choice_list()) all += (all.empty() ? "" : "|") + c;
    h += " {" + all + "}";
  } else if (def.bounded() && def.type != ParamType::flag) {
    h += " " + range_text(def);
  }
  if (def.default_text && def.type != ParamType::flag) h += std::string(" (default ") + def.default_text + ")";
  return h;
}

Json params_json(const Params& params, unsigned command, bool with_segmentation) {
  Json obj = Json::object();
  for (const auto& def : param_table()) {
    if (!(def.commands & command) || def.type == ParamType::flag || !def.recorded) continue;
    if (!with_segmentation && (def.commands & cmd_segment) && !(def.commands & cmd_relight)) continue;
    Json v = param_json(params, def);
    if (v.type() == Json::Type::null) continue;
    obj.set(def.name, std::move(v));
  }
  return obj;
}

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

} // namespace vitrail
