#pragma once
// The certificate of diskcert plane in words: text, Markdown and a figure (its JSON is
// records/plane_record.hpp; numbers from verify/plane_certificate.hpp).
#include <string>

#include "records/plane_record.hpp"
#include "verify/plane_certificate.hpp"

namespace diskcert {

std::string plane_text(const plane_result& r);
// The large-b chart's part of plane_text.
std::string large_b_text(const plane_large_b& c);
// The certificate in words (Markdown): the set, the verdict, the boxes by kind with what each proves,
// the delta = 0 chains, what lies outside S, the method.
std::string plane_markdown(const plane_result& r);
// The boxes drawn in (a, log10 b), coloured by kind (the certified-stable area shaded green; white is
// outside S); a set beyond b = 20 alone: its chart's boxes in (1/b, tau).  An illustration: the
// certificate is the box list.
std::string plane_svg(const plane_result& r);

}  // namespace diskcert
