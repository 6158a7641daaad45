// The checker for diagram.json (see checker.hpp): every box of every chain is proved again from its
// exact ends (verify/chain_box.hpp, chain_box_holds), each chain's boxes must be consecutive in a except
// at its recorded gaps, and the resonance curve's certify certificate is rechecked as any other.
#include <mpfr.h>

#include "verify/curve_certificate.hpp"
#include "check/parts.hpp"
#include "check/derived.hpp"
#include "check/reading.hpp"
#include <iterator>
#include "verify/chain_box.hpp"
#include "model/first_approximation.hpp"
#include "util/parallel.hpp"
#include "util/enum_text.hpp"

namespace diskcert::check_detail {

// An exact end that must be a double (the chains are in double intervals).
double exact_double(const json::value& b, const std::string& key) {
  const mp_real x = exact_of(need_string(b, key), key);
  const double d = mpfr_get_d(x.get(), MPFR_RNDN);
  if (mpfr_cmp_d(x.get(), d) != 0) fail(check_item::format, key + " '" + need_string(b, key) + "' is not a double");
  return d;
}

curve_box exact_curve_box(const json::value& b) {
  return {exact_double(b, "a_lo"), exact_double(b, "a_hi"), exact_double(b, "b_lo"), exact_double(b, "b_hi")};
}

namespace {

chain_kind kind_of(const std::string& k) {
  if (const auto c = enum_of_text(k, std::array{chain_kind::border, chain_kind::resonance, chain_kind::delta_zero}, chain_kind_text)) return *c;
  fail(check_item::format, "unknown chain kind '" + k + "'");
}

}  // namespace

void check_chain(int l, const json::value& chain, chain_kind k, int threads, int& items) {
  if (kind_of(need_string(chain, "kind")) != k)
    fail(check_item::derived, "a chain of kind '" + need_string(chain, "kind") + "' where the certificate's chain is of kind '" + chain_kind_text(k) + "'");
  const std::string name = "region " + std::to_string(l) + " " + chain_kind_text(k);
  if (need_string(chain, "guarantee") != chain_guarantee_text(k, l)) fail(check_item::derived, name + ": the guarantee is not the one its boxes are proved to have");
  const json::array& boxes = need_array(chain, "boxes");
  std::vector<curve_box> bx;
  for (const json::value& b : boxes) bx.push_back(exact_curve_box(b));
  std::vector<char> holds(bx.size(), 0);
  parallel_for(bx.size(), threads, [&](size_t i) { holds[i] = chain_box_holds(k, l, bx[i]); });
  long breaks = 0;
  double prev_hi = 0;
  for (size_t i = 0; i < boxes.size(); ++i) {
    const curve_box& b = bx[i];
    if (!holds[i])
      fail(check_item::chain_box, name + " box " + std::to_string(i) + " (a from " + need_string(boxes[i], "a_lo") + "): its guarantee does not hold");
    if (i > 0 && b.a_lo < prev_hi) fail(check_item::chain_cover, name + " box " + std::to_string(i) + " overlaps the one before it in a");
    if (i > 0 && b.a_lo != prev_hi) ++breaks;
    prev_hi = b.a_hi;
    ++items;
  }
  const long long gaps = need_integer(chain, "gaps");
  if (breaks != (k == chain_kind::delta_zero ? gaps : 0))
    fail(check_item::chain_cover, name + ": " + std::to_string(breaks) + " break(s) between consecutive boxes, " + std::to_string(gaps) + " gap(s) recorded");
  ++items;
}

bool is_diagram_certificate(const json::value& doc) {
  const json::value* k = doc.peek("kind");
  return k && k->as_string() && *k->as_string() == "diagram";
}

// A region's chains: the border, the resonance curve and delta = 0, in that order (their kinds derived).
void check_region_chains(int l, const json::value& r, int threads, int& items) {
  const json::array& chains = need_array(r, "chains");
  constexpr chain_kind order[] = {chain_kind::border, chain_kind::resonance, chain_kind::delta_zero};
  if (chains.size() != std::size(order)) fail(check_item::derived, "region " + std::to_string(l) + " has " + std::to_string(chains.size()) + " chains, not the border, resonance and delta_zero ones");
  for (size_t k = 0; k < chains.size(); ++k) check_chain(l, chains[k], order[k], threads, items);
}

void check_diagram(const json::value& doc, const check_options& opts, int& items) {
  need_string(doc, "kind");  // "diagram": the kind (kind_of)
  if (need_string(doc, "box_arithmetic") != interval_traits<idouble>::name) fail(check_item::format, "the chains' boxes are rechecked in double intervals, not " + need_string(doc, "box_arithmetic"));
  for (const char* key : provenance_keys) provenance(doc, key);
  for (const json::value& r : need_array(doc, "regions")) {
    const long long l = need_integer(r, "region");
    if (l < 1 || l > max_region) fail(check_item::region, "region " + std::to_string(l));
    check_region_chains(static_cast<int>(l), r, opts.threads, items);
    // the diagram's curve compares no published value; read as strictly as any certify certificate
    const certify_result c = check_certify(need(r, "resonance_certificate"), certify_expectation{}, opts, items);
    if (c.region != l) fail(check_item::region, "the resonance certificate of region " + std::to_string(l) + " is for region " + std::to_string(c.region));
  }
}

}  // namespace diskcert::check_detail
