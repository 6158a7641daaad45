#pragma once
// A minimal JSON writer with insertion-ordered objects: certificates are read by people
// as well as by programs, so keys keep the order in which they were written.
#include <memory>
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

private:
  void write(std::string& out, int indent, int depth) const;
  std::variant<std::nullptr_t, bool, long long, double, std::string, std::shared_ptr<object>, std::shared_ptr<array>> v_;
};

std::string escape(const std::string& s);

}  // namespace diskcert::json
