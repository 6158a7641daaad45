#pragma once
// A validator for the subset of JSON Schema (draft 2020-12) that doc/schemas uses: `type` (a name or a
// list of names), `properties`, `required`, `additionalProperties: false` and `items`.  It reads the
// schema with peek (marking nothing read in either document).
#include <string>

#include "json/json.hpp"

namespace testing_support {

inline bool has_type(const diskcert::json::value& v, const std::string& t) {
  if (t == "null") return v.is_null();
  if (t == "boolean") return v.as_bool().has_value();
  if (t == "integer") return v.as_integer().has_value();
  if (t == "number") return v.as_number().has_value();
  if (t == "string") return v.as_string() != nullptr;
  if (t == "array") return v.as_array() != nullptr;
  if (t == "object") return v.as_object() != nullptr;
  return false;
}

// The first violation of `schema` by `doc`, as "path: what" ("" when doc conforms).
inline std::string schema_violation(const diskcert::json::value& doc, const diskcert::json::value& schema, const std::string& path = "$") {
  using diskcert::json::value;
  if (const value* type = schema.peek("type")) {
    bool ok = false;
    std::string names;
    if (const auto* s = type->as_string()) ok = has_type(doc, *s), names = *s;
    if (const auto* list = type->as_array())
      for (const value& t : *list) ok = ok || has_type(doc, *t.as_string()), names += (names.empty() ? "" : "|") + *t.as_string();
    if (!ok) return path + ": not of type " + names;
  }
  if (const auto* o = doc.as_object()) {
    const value* props = schema.peek("properties");
    if (const value* req = schema.peek("required"))
      for (const value& k : *req->as_array())
        if (!doc.peek(*k.as_string())) return path + ": required key '" + *k.as_string() + "' missing";
    const value* extra = schema.peek("additionalProperties");
    const bool closed = extra && extra->as_bool() && !*extra->as_bool();
    for (const auto& [k, v] : *o) {
      const value* sub = props ? props->peek(k) : nullptr;
      if (!sub) {
        if (closed) return path + ": key '" + k + "' is not in the schema";
        continue;
      }
      if (std::string why = schema_violation(v, *sub, path + "." + k); !why.empty()) return why;
    }
  }
  if (const auto* a = doc.as_array())
    if (const value* items = schema.peek("items"))
      for (size_t i = 0; i < a->size(); ++i)
        if (std::string why = schema_violation((*a)[i], *items, path + "[" + std::to_string(i) + "]"); !why.empty()) return why;
  return "";
}

}  // namespace testing_support
