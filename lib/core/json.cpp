#include "core/json.hpp"

#include <cmath>
#include <cstdio>

namespace vitrail {

Json Json::vec3(double x, double y, double z) {
  Json a = array();
  a.push(x);
  a.push(y);
  a.push(z);
  return a;
}

Json& Json::set(const std::string& key, Json value) {
  for (auto& m : members_)
    if (m.first == key) {
      m.second = std::move(value);
      return *this;
    }
  members_.emplace_back(key, std::move(value));
  return *this;
}

Json& Json::push(Json value) {
  items_.push_back(std::move(value));
  return *this;
}

const Json* Json::find(const std::string& key) const {
  for (const auto& m : members_)
    if (m.first == key) return &m.second;
  return nullptr;
}

std::string json_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size() + 2);
  out.push_back('"');
  for (unsigned char c : s) {
    switch (c) {
    case '"': out += "\\\""; break;
    case '\\': out += "\\\\"; break;
    case '\n': out += "\\n"; break;
    case '\r': out += "\\r"; break;
    case '\t': out += "\\t"; break;
    default:
      if (c < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", c);
        out += buf;
      } else {
        out.push_back(static_cast<char>(c));
      }
    }
  }
  out.push_back('"');
  return out;
}

void Json::dump_to(std::string& out) const {
  switch (type_) {
  case Type::null: out += "null"; break;
  case Type::boolean: out += b_ ? "true" : "false"; break;
  case Type::integer: out += std::to_string(i_); break;
  case Type::number: {
    if (!std::isfinite(d_)) { // JSON has no NaN/Inf
      out += "null";
      break;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", d_);
    out += buf;
    break;
  }
  case Type::string: out += json_escape(s_); break;
  case Type::array: {
    out.push_back('[');
    for (std::size_t k = 0; k < items_.size(); ++k) {
      if (k) out.push_back(',');
      items_[k].dump_to(out);
    }
    out.push_back(']');
    break;
  }
  case Type::object: {
    out.push_back('{');
    for (std::size_t k = 0; k < members_.size(); ++k) {
      if (k) out.push_back(',');
      out += json_escape(members_[k].first);
      out.push_back(':');
      members_[k].second.dump_to(out);
    }
    out.push_back('}');
    break;
  }
  }
}

std::string Json::dump() const {
  std::string out;
  dump_to(out);
  return out;
}

} // namespace vitrail
