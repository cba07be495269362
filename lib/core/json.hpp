// A small ordered JSON value for --json output and output metadata.  Keys keep their
// insertion order so that the output is stable and documented field by field.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace vitrail {

class Json {
public:
  enum class Type { null, boolean, number, integer, string, array, object };

  Json() = default;
  Json(std::nullptr_t) {}
  Json(bool b) : type_(Type::boolean), b_(b) {}
  Json(double d) : type_(Type::number), d_(d) {}
  Json(float d) : type_(Type::number), d_(d) {}
  Json(int i) : type_(Type::integer), i_(i) {}
  Json(long i) : type_(Type::integer), i_(i) {}
  Json(long long i) : type_(Type::integer), i_(i) {}
  Json(unsigned long i) : type_(Type::integer), i_(static_cast<std::int64_t>(i)) {}
  Json(unsigned long long i) : type_(Type::integer), i_(static_cast<std::int64_t>(i)) {}
  Json(const char* s) : type_(Type::string), s_(s) {}
  Json(std::string s) : type_(Type::string), s_(std::move(s)) {}

  static Json array() { Json j; j.type_ = Type::array; return j; }
  static Json object() { Json j; j.type_ = Type::object; return j; }
  static Json vec3(double x, double y, double z);

  Type type() const { return type_; }

  // Object: sets key (replacing an existing one in place).  Array: appends.
  Json& set(const std::string& key, Json value);
  Json& push(Json value);
  const Json* find(const std::string& key) const;
  // Object: the members in order.
  const std::vector<std::pair<std::string, Json>>& members() const { return members_; }

  // Compact one-line serialisation (one object per line on stdout).
  std::string dump() const;

private:
  void dump_to(std::string& out) const;

  Type type_ = Type::null;
  bool b_ = false;
  double d_ = 0;
  std::int64_t i_ = 0;
  std::string s_;
  std::vector<Json> items_;
  std::vector<std::pair<std::string, Json>> members_;
};

std::string json_escape(const std::string& s);

} // namespace vitrail
