#pragma once
// Checked parsing of user input (command-line options, claim files): every number is refused with
// an input_error naming what it is for, never converted out of range.
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace diskcert {

// Bad input: the message says what was expected and what was given.
struct input_error : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// A file or stream that cannot be read or written (exit code 6).
struct io_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Strict integer parse in [lo, hi]; `what` names the option in the message.
long parse_integer(const std::string& text, long lo, long hi, const std::string& what);

// A decimal value as the double nearest to it, checked: a plain decimal, finite and normal as a
// double (no overflow to infinity, no underflow), and lo < value < hi.  Otherwise input_error
// naming `what` (e.g. "--tol must be a decimal in (0, 0.5), got '1e-400'").
double parse_decimal(const std::string& text, double lo, double hi, const std::string& what);

// Whether a decimal literal is exactly 0: its digits before any exponent are all 0 ("0", "0.00", "+0e5").
bool decimal_is_zero(const std::string& text);

// A range end meaning infinity: "inf" or "infinity".
inline bool is_infinite_end(const std::string& end) { return end == "inf" || end == "infinity"; }

// Two decimal strings with 0 < LO < HI < max_b, each parsed as above; with zero_start, LO may also be
// exactly 0 (a resonance curve's range, whose small-b tail is then certified).  With infinite_end, HI may
// be "inf" or "infinity" (a whole curve to infinity, whose large-b tail is then certified); otherwise it is
// refused with its own message.
std::pair<std::string, std::string> parse_b_range(const std::string& lo, const std::string& hi, const std::string& what, double max_b = 1e300,
                                                  bool zero_start = false, bool infinite_end = false);

// The whole of a file; io_error if it cannot be read.
std::string read_text_file(const std::string& path);
// The same, or nullopt if it cannot be read (for callers that report that in their own terms).
std::optional<std::string> try_read_text_file(const std::string& path);

}  // namespace diskcert
