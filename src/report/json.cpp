#include "report/json.hpp"

#include <cmath>
#include <cstdio>

namespace diskcert::json {

std::string escape(const std::string& s) {
  std::string o = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      case '\r': o += "\\r"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          o += buf;
        } else {
          o += static_cast<char>(c);
        }
    }
  }
  return o + "\"";
}

std::string value::dump(int indent) const {
  std::string out;
  write(out, indent, 0);
  return out;
}

void value::write(std::string& out, int indent, int depth) const {
  const auto nl = [&](int d) {
    if (indent < 0) return;
    out += '\n';
    out.append(static_cast<size_t>(indent * d), ' ');
  };
  if (std::holds_alternative<std::nullptr_t>(v_)) {
    out += "null";
  } else if (auto b = std::get_if<bool>(&v_)) {
    out += *b ? "true" : "false";
  } else if (auto i = std::get_if<long long>(&v_)) {
    out += std::to_string(*i);
  } else if (auto d = std::get_if<double>(&v_)) {
    // Statistics only (timings, counts): never an enclosure, which is always a string pair.
    if (!std::isfinite(*d)) { out += "null"; return; }
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", *d);
    out += buf;
  } else if (auto s = std::get_if<std::string>(&v_)) {
    out += escape(*s);
  } else if (auto o = std::get_if<std::shared_ptr<object>>(&v_)) {
    if ((*o)->empty()) { out += "{}"; return; }
    out += '{';
    bool first = true;
    for (const auto& [k, v] : **o) {
      if (!first) out += ',';
      first = false;
      nl(depth + 1);
      out += escape(k);
      out += indent < 0 ? ":" : ": ";
      v.write(out, indent, depth + 1);
    }
    nl(depth);
    out += '}';
  } else if (auto a = std::get_if<std::shared_ptr<array>>(&v_)) {
    if ((*a)->empty()) { out += "[]"; return; }
    out += '[';
    bool first = true;
    for (const auto& v : **a) {
      if (!first) out += ',';
      first = false;
      nl(depth + 1);
      v.write(out, indent, depth + 1);
    }
    nl(depth);
    out += ']';
  }
}

}  // namespace diskcert::json
