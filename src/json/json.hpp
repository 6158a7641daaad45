#pragma once
// A minimal JSON writer and reader with insertion-ordered objects: certificates are read by people
// as well as by programs, so keys keep the order in which they were written.  The reader (parse)
// serves the certificate checker: numbers are kept as written (long long when integral, else
// double); every enclosure in a certificate is a pair of strings, never a JSON number.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace diskcert::json {

class value;
using object = std::vector<std::pair<std::string, value>>;
using array = std::vector<value>;

class value {
public:
  value() : v_(nullptr) {}
  value(std::nullptr_t) : v_(nullptr) {}
  value(bool b) : v_(b) {}
  value(int i) : v_(static_cast<long long>(i)) {}
  value(long i) : v_(static_cast<long long>(i)) {}
  value(long long i) : v_(i) {}
  value(double d) : v_(d) {}
  value(const char* s) : v_(std::string(s)) {}
  value(std::string s) : v_(std::move(s)) {}
  value(object o) : v_(std::make_shared<object>(std::move(o))) {}
  value(array a) : v_(std::make_shared<array>(std::move(a))) {}

  // Serialise; indent < 0 gives one line.
  std::string dump(int indent = 2) const;

  // Reading: nullptr / nullopt when the value is not of that kind (or the key is absent).
  bool is_null() const { return std::holds_alternative<std::nullptr_t>(v_); }
  const object* as_object() const;
  const array* as_array() const;
  const std::string* as_string() const;
  std::optional<bool> as_bool() const;
  std::optional<long long> as_integer() const;
  std::optional<double> as_number() const;
  // The member `key` of an object.  find marks the member as read (see first_unread); peek and has
  // do not (a reader that only tells kinds of documents apart).
  const value* find(const std::string& key) const;
  const value* peek(const std::string& key) const;
  bool has(const std::string& key) const { return peek(key) != nullptr; }
  // Reading is recorded so that a strict reader can refuse what it never looked at: find marks the
  // member it returns; mark_read marks this value and everything below it (a subtree taken whole,
  // such as provenance that is carried unchecked).
  bool was_read() const { return read_; }
  void mark_read() const;
  // Editing in place (tests that mutate certificates): a copy of a value shares its object or array.
  object* edit_object();
  array* edit_array();
  value* edit(const std::string& key);

private:
  void write(std::string& out, int indent, int depth) const;
  std::variant<std::nullptr_t, bool, long long, double, std::string, std::shared_ptr<object>, std::shared_ptr<array>> v_;
  mutable bool read_ = false;
};

// The path ("a.b[3].c") of the first member of an object below v that was never read (found), where
// every member of a read object and every element of a read array counts: a read array's objects are
// walked too.  nullopt when everything was read.
std::optional<std::string> first_unread(const value& v);
// Every such path, at most `most` of them.
std::vector<std::string> unread_paths(const value& v, size_t most = static_cast<size_t>(-1));

std::string escape(const std::string& s);

// Parses a JSON text (RFC 8259, strictly: a key repeated in one object, a leading zero, a control
// character inside a string or a lone surrogate is an error); throws std::invalid_argument naming the
// offset of the first error.
value parse(const std::string& text);

// Typed fields of an object for readers of certificates: a missing field or one of another type calls
// bad(message), which must not return (each reader throws its own error: the checker a failed format item,
// plane merge an input_error).  One wording of those messages, in one place.
template <class Bad>
const value& need(const value& v, const std::string& key, Bad&& bad) {
  const value* f = v.find(key);
  if (!f) bad("missing field '" + key + "'");
  return *f;
}
template <class Bad>
std::string need_string(const value& v, const std::string& key, Bad&& bad) {
  const std::string* s = need(v, key, bad).as_string();
  if (!s) bad("field '" + key + "' is not a string");
  return *s;
}
template <class Bad>
long long need_integer(const value& v, const std::string& key, Bad&& bad) {
  const auto i = need(v, key, bad).as_integer();
  if (!i) bad("field '" + key + "' is not an integer");
  return *i;
}
template <class Bad>
bool need_bool(const value& v, const std::string& key, Bad&& bad) {
  const auto b = need(v, key, bad).as_bool();
  if (!b) bad("field '" + key + "' is not true or false");
  return *b;
}
template <class Bad>
const array& need_array(const value& v, const std::string& key, Bad&& bad) {
  const array* a = need(v, key, bad).as_array();
  if (!a) bad("field '" + key + "' is not an array");
  return *a;
}

}  // namespace diskcert::json
