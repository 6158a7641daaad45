#include "json/json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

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

const object* value::as_object() const {
  auto o = std::get_if<std::shared_ptr<object>>(&v_);
  return o ? o->get() : nullptr;
}
const array* value::as_array() const {
  auto a = std::get_if<std::shared_ptr<array>>(&v_);
  return a ? a->get() : nullptr;
}
const std::string* value::as_string() const { return std::get_if<std::string>(&v_); }
std::optional<bool> value::as_bool() const {
  if (auto b = std::get_if<bool>(&v_)) return *b;
  return std::nullopt;
}
std::optional<long long> value::as_integer() const {
  if (auto i = std::get_if<long long>(&v_)) return *i;
  return std::nullopt;
}
std::optional<double> value::as_number() const {
  if (auto i = std::get_if<long long>(&v_)) return static_cast<double>(*i);
  if (auto d = std::get_if<double>(&v_)) return *d;
  return std::nullopt;
}
object* value::edit_object() {
  auto o = std::get_if<std::shared_ptr<object>>(&v_);
  return o ? o->get() : nullptr;
}
array* value::edit_array() {
  auto a = std::get_if<std::shared_ptr<array>>(&v_);
  return a ? a->get() : nullptr;
}
value* value::edit(const std::string& key) {
  object* o = edit_object();
  if (!o) return nullptr;
  for (auto& [k, v] : *o)
    if (k == key) return &v;
  return nullptr;
}

const value* value::find(const std::string& key) const {
  const value* v = peek(key);
  if (v) v->read_ = true;
  return v;
}

const value* value::peek(const std::string& key) const {
  const object* o = as_object();
  if (!o) return nullptr;
  for (const auto& [k, v] : *o)
    if (k == key) return &v;
  return nullptr;
}

void value::mark_read() const {
  read_ = true;
  if (const object* o = as_object())
    for (const auto& m : *o) m.second.mark_read();
  if (const array* a = as_array())
    for (const auto& e : *a) e.mark_read();
}

namespace {
void unread_below(const value& v, const std::string& path, std::vector<std::string>& out, size_t most) {
  if (const object* o = v.as_object()) {
    for (const auto& [k, m] : *o) {
      if (out.size() >= most) return;
      const std::string p = path.empty() ? k : path + "." + k;
      if (!m.was_read()) out.push_back(p);
      else unread_below(m, p, out, most);
    }
  }
  if (const array* a = v.as_array())
    for (size_t i = 0; i < a->size() && out.size() < most; ++i) unread_below((*a)[i], path + "[" + std::to_string(i) + "]", out, most);
}
}  // namespace

std::vector<std::string> unread_paths(const value& v, size_t most) {
  std::vector<std::string> out;
  unread_below(v, "", out, most);
  return out;
}

std::optional<std::string> first_unread(const value& v) {
  const std::vector<std::string> u = unread_paths(v, 1);
  if (u.empty()) return std::nullopt;
  return u.front();
}

namespace {
class reader {
public:
  explicit reader(const std::string& t) : t_(t) {}
  value document() {
    value v = any();
    skip();
    if (i_ != t_.size()) fail("trailing characters");
    return v;
  }

private:
  [[noreturn]] void fail(const std::string& why) const { throw std::invalid_argument("JSON: " + why + " at offset " + std::to_string(i_)); }
  void skip() {
    while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\n' || t_[i_] == '\t' || t_[i_] == '\r')) ++i_;
  }
  bool eat(char c) {
    skip();
    if (i_ < t_.size() && t_[i_] == c) { ++i_; return true; }
    return false;
  }
  void expect(char c) {
    if (!eat(c)) fail(std::string("expected '") + c + "'");
  }
  bool word(const char* w) {
    const size_t n = std::char_traits<char>::length(w);
    if (t_.compare(i_, n, w) != 0) return false;
    i_ += n;
    return true;
  }
  value any() {
    if (++depth_ > 200) fail("nesting too deep");
    skip();
    if (i_ >= t_.size()) fail("unexpected end");
    value v;
    const char c = t_[i_];
    if (c == '{') v = obj();
    else if (c == '[') v = arr();
    else if (c == '"') v = str();
    else if (word("null")) v = nullptr;
    else if (word("true")) v = true;
    else if (word("false")) v = false;
    else v = num();
    --depth_;
    return v;
  }
  value obj() {
    expect('{');
    object o;
    if (eat('}')) return o;
    do {
      skip();
      const size_t at = i_;
      std::string k = str_raw();
      for (const auto& m : o)
        if (m.first == k) { i_ = at; fail("the key \"" + k + "\" appears twice in one object"); }
      expect(':');
      o.emplace_back(std::move(k), any());
    } while (eat(','));
    expect('}');
    return o;
  }
  value arr() {
    expect('[');
    array a;
    if (eat(']')) return a;
    do a.push_back(any());
    while (eat(','));
    expect(']');
    return a;
  }
  value str() { return str_raw(); }
  std::string str_raw() {
    skip();
    if (i_ >= t_.size() || t_[i_] != '"') fail("expected a string");
    ++i_;
    std::string s;
    while (true) {
      if (i_ >= t_.size()) fail("unterminated string");
      const char c = t_[i_++];
      if (c == '"') return s;
      if (static_cast<unsigned char>(c) < 0x20) fail("a control character inside a string");
      if (c != '\\') { s += c; continue; }
      if (i_ >= t_.size()) fail("unterminated escape");
      const char e = t_[i_++];
      switch (e) {
        case '"': s += '"'; break;
        case '\\': s += '\\'; break;
        case '/': s += '/'; break;
        case 'n': s += '\n'; break;
        case 't': s += '\t'; break;
        case 'r': s += '\r'; break;
        case 'b': s += '\b'; break;
        case 'f': s += '\f'; break;
        case 'u': unicode(s); break;
        default: fail("bad escape");
      }
    }
  }
  // A number by RFC 8259's grammar: -? (0 | [1-9][0-9]*) (. [0-9]+)? ([eE] [+-]? [0-9]+)?
  size_t digits() {
    const size_t from = i_;
    while (i_ < t_.size() && t_[i_] >= '0' && t_[i_] <= '9') ++i_;
    return i_ - from;
  }
  value num() {
    const size_t start = i_;
    bool integral = true;
    if (i_ < t_.size() && t_[i_] == '-') ++i_;
    const size_t int_start = i_;
    const size_t n_int = digits();
    if (n_int == 0) fail("expected a value");
    if (n_int > 1 && t_[int_start] == '0') fail("a number with a leading zero");
    if (i_ < t_.size() && t_[i_] == '.') {
      ++i_;
      integral = false;
      if (digits() == 0) fail("malformed number");
    }
    if (i_ < t_.size() && (t_[i_] == 'e' || t_[i_] == 'E')) {
      ++i_;
      integral = false;
      if (i_ < t_.size() && (t_[i_] == '+' || t_[i_] == '-')) ++i_;
      if (digits() == 0) fail("malformed number");
    }
    const std::string n = t_.substr(start, i_ - start);
    try {
      size_t used = 0;
      if (integral) {
        const long long v = std::stoll(n, &used);
        if (used == n.size()) return v;
      }
      const double d = std::stod(n, &used);
      if (used != n.size()) fail("malformed number");
      return d;
    } catch (const std::logic_error&) {
      fail("a number out of range");
    }
  }
  unsigned hex4() {
    if (i_ + 4 > t_.size()) fail("short \\u escape");
    unsigned cp = 0;
    for (int k = 0; k < 4; ++k) {
      const char h = t_[i_++];
      const int d = (h >= '0' && h <= '9') ? h - '0' : (h >= 'a' && h <= 'f') ? h - 'a' + 10 : (h >= 'A' && h <= 'F') ? h - 'A' + 10 : -1;
      if (d < 0) fail("bad \\u escape");
      cp = cp * 16 + static_cast<unsigned>(d);
    }
    return cp;
  }
  // A \u escape (after the "\u"), a surrogate pair joined; UTF-8 appended to s.
  void unicode(std::string& s) {
    unsigned cp = hex4();
    if (cp == 0) fail("a NUL character (\\u0000) in a string");
    if (cp >= 0xDC00 && cp <= 0xDFFF) fail("a lone low surrogate");
    if (cp >= 0xD800 && cp <= 0xDBFF) {
      if (!(i_ + 2 <= t_.size() && t_[i_] == '\\' && t_[i_ + 1] == 'u')) fail("a lone high surrogate");
      i_ += 2;
      const unsigned lo = hex4();
      if (lo < 0xDC00 || lo > 0xDFFF) fail("a lone high surrogate");
      cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
    }
    if (cp < 0x80) s += static_cast<char>(cp);
    else if (cp < 0x800) { s += static_cast<char>(0xC0 | (cp >> 6)); s += static_cast<char>(0x80 | (cp & 0x3F)); }
    else if (cp < 0x10000) { s += static_cast<char>(0xE0 | (cp >> 12)); s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F)); s += static_cast<char>(0x80 | (cp & 0x3F)); }
    else {
      s += static_cast<char>(0xF0 | (cp >> 18));
      s += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      s += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }
  const std::string& t_;
  size_t i_ = 0;
  int depth_ = 0;
};
}  // namespace

value parse(const std::string& text) { return reader(text).document(); }

}  // namespace diskcert::json
