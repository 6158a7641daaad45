#pragma once
// The inverse of an enumeration's one rendering function: the value whose text is t, found by that
// function itself, so that a name read back (a claim file, a certificate) and the name written are the
// same table.  Control flow then works on the value, never on the string.
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace diskcert {

// The value among `all` whose text(e) is t, or nullopt.
template <class E, std::size_t N>
std::optional<E> enum_of_text(std::string_view t, const std::array<E, N>& all, const char* (*text)(E)) {
  for (E e : all)
    if (t == text(e)) return e;
  return std::nullopt;
}

}  // namespace diskcert
