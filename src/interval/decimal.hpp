#pragma once
// Decimal input and output of intervals.
//
// parse_interval<I>(s): the tightest I enclosing the real number(s) the string denotes.
//   Accepted forms:  "1.18188"  "-2.5e-3"   (a point: enclosed, since 1.18188 is no double)
//                    "1.2+-1e-3"            (the box [1.2 - 1e-3, 1.2 + 1e-3])
//                    "[1.1,1.3]"            (a box given by its ends)
//   Each decimal is converted by MPFR (mpfr_strtofr) rounded down for a lower end and up
//   for an upper end, so the result contains the exact decimal box.  Anything else --
//   empty strings, trailing characters, nan, inf, hexadecimal, lo > hi, a negative
//   radius, values outside the endpoint range -- throws std::invalid_argument with a
//   message that quotes the input.
//
// format_lower / format_upper: a decimal string <= (resp. >=) the endpoint, with the
//   given number of significant digits (mpfr_get_str, rounded toward -inf / +inf), in
//   the form "d.ddde[+-]N".  Printed pairs are therefore rigorous enclosures too.
#include <string>
#include <string_view>
#include <utility>

#include "interval/interval.hpp"

namespace diskcert {

template <class I>
I parse_interval(std::string_view text);

// Significant digits printed for an arithmetic at `bits` of precision: at least 17, and
// enough to show the precision actually carried.
int output_digits(mpfr_prec_t bits);

template <class I>
std::string format_lower(const I& x, int digits);
template <class I>
std::string format_upper(const I& x, int digits);

// Decimal string of an MPFR number rounded in direction rnd.
std::string format_mpfr(mpfr_srcptr x, int digits, mpfr_rnd_t rnd);

// A double for people, as the decimal it was most likely stated as: the shortest decimal d with
// x <= d <= the next double above x (rnd = MPFR_RNDU) or the previous double below x <= d <= x
// (MPFR_RNDD), so "b <= d" (resp. ">= d") stays true and d is x to within one ulp: 0.3 for the double
// nearest 0.3, 20 for 20.  Plain notation for exponents -5..6 ("0.001", "20"), else "d.ddde-N".
std::string decimal_for_people(double x, mpfr_rnd_t rnd);

// True if text is a plain decimal number: [+-]digits[.digits][e[+-]digits] (or .digits).
bool is_decimal_literal(std::string_view text);

}  // namespace diskcert
