// The checker derives; it does not read.  Genuine claim reports and certify certificates are edited so
// that they state something false, as a hostile referee would, and each edit must be refused at the
// item it breaks: a false `certified` built on brackets whose existence is denied, a whole curve with
// its zeros and sections removed, a widened bracket under `witness: map`, words of a claim report
// changed, a repeated or an unknown key; and random edits of every kind (a digit, a boolean, a key
// removed, an array element dropped or repeated) anywhere but in the provenance.
#define BOOST_TEST_MODULE check_derive
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <mpfr.h>

#include <random>

#include "check/checker.hpp"
#include "interval/decimal.hpp"
#include "certify/claim_job.hpp"
#include "proof/claim.hpp"
#include "report/certificate.hpp"
#include "report/claim_report.hpp"
#include "test_support.hpp"

using namespace diskcert;
namespace fs = std::filesystem;

namespace std {
inline ostream& operator<<(ostream& o, diskcert::check_item i) { return o << diskcert::check_item_text(i); }
}  // namespace std

namespace {

claim claim_of(const std::string& text, const std::string& file) { return parse_claim_text(text, file); }

// A claim report made in-process exactly as `prove` makes it, as text.
std::string report_text(const claim& c) {
  const std::vector<published_endpoint> pub = published_for(c, read_published(default_published_path()));
  const certify_result r = certify_region(certify_job(c, pub));
  return claim_report_json(c, judge(c, r), certify_json(r)).dump();
}

const claim& section_claim() {
  static const claim c = claim_of("claim: section\nregion: 1\npublished: 1.18188 1.26758\nrange: 1.0 1.4\nwidth: 1e-20\n", "not-a-file/region1-section.claim");
  return c;
}
const std::string& section_text() {
  static const std::string t = report_text(section_claim());
  return t;
}
const std::string& endpoint_map_text() {
  static const std::string t = report_text(claim_of("claim: endpoint\nregion: 1\nside: left\npublished: 1.18188\nwidth: 1e-30\nwitness: map\n", "not-a-file/left-map.claim"));
  return t;
}

check_result checked(const json::value& v) { return check_document(v); }

json::value& at(json::value& v, const std::string& key) {
  json::value* f = v.edit(key);
  BOOST_REQUIRE_MESSAGE(f, "no key " + key);
  return *f;
}
json::array& arr(json::value& v, const std::string& key) { return *at(v, key).edit_array(); }

// [lo, hi] as exact ends (doubles) with decimals rounded outward to 12 digits.
void set_bracket(json::value& z, double lo, double hi) {
  at(at(z, "b_exact"), "lo") = exact_hex(mp_real(lo));
  at(at(z, "b_exact"), "hi") = exact_hex(mp_real(hi));
  at(at(z, "b"), "lo") = decimal_down(mp_real(lo), 12);
  at(at(z, "b"), "hi") = decimal_up(mp_real(hi), 12);
}
void set_empty_enclosure(json::value& v) {
  at(v, "lo") = "";
  at(v, "hi") = "";
}

}  // namespace

BOOST_AUTO_TEST_CASE(genuine_reports_pass) {
  for (const std::string* t : {&section_text(), &endpoint_map_text()}) {
    const check_result r = checked(json::parse(*t));
    BOOST_TEST(r.ok(), r.detail);
  }
}

// Both ends denied existence, with invented brackets at the printed values, the comparisons removed
// and the verdict set to certified: the sections and the claim are derived from the re-proved
// brackets, so the file's statements cannot stand.
BOOST_AUTO_TEST_CASE(a_certified_section_on_denied_brackets_is_refused) {
  json::value v = json::parse(section_text());
  json::value& cert = at(v, "certificate");
  for (auto& z : arr(cert, "endpoints")) {
    const bool left = *at(z, "side").as_string() == "left";
    set_bracket(z, left ? 1.18187 : 1.26757, left ? 1.18189 : 1.26759);
    at(z, "exists") = false;
    at(z, "unique") = false;
    json::value& proof = at(z, "proof");
    at(proof, "paper_sign_change") = false;
    set_empty_enclosure(at(proof, "value_at_lo"));
    set_empty_enclosure(at(proof, "value_at_hi"));
    set_empty_enclosure(at(proof, "derivative"));
  }
  arr(cert, "published_checks").clear();
  at(at(cert, "tolerance"), "met") = false;
  at(v, "verdict") = "certified";
  const check_result r = checked(v);
  BOOST_TEST(r.failed == check_item::structure, r.detail);
  // the first edit alone (existence denied on a genuine bracket) is refused at existence
  json::value w = json::parse(section_text());
  at(arr(at(w, "certificate"), "endpoints").front(), "exists") = false;
  BOOST_TEST(checked(w).failed == check_item::zero_existence);
}

// A whole curve with no section: the boxes that hold one simple zero each need their bracket.
BOOST_AUTO_TEST_CASE(a_whole_curve_without_its_zeros_is_refused) {
  json::value v = json::parse(section_text());
  json::value& cert = at(v, "certificate");
  for (const char* k : {"endpoints", "published_checks", "sections", "delta_zero", "flagged_points", "decided_points"}) arr(cert, k).clear();
  const check_result r = checked(v);
  BOOST_TEST(r.failed == check_item::structure, r.detail);
  BOOST_TEST(r.detail.find("holds one simple zero") != std::string::npos, r.detail);
  // a zero's bracket repeated: the box holding one simple zero then holds two listed brackets
  json::value w = json::parse(section_text());
  json::array& ends = arr(at(w, "certificate"), "endpoints");
  ends.push_back(json::parse(ends.front().dump()));
  BOOST_TEST(checked(w).failed != check_item::none);
}

// witness: map does not skip uniqueness, width or precision: a bracket widened to [1.0, 1.3].
BOOST_AUTO_TEST_CASE(a_widened_bracket_under_the_map_witness_is_refused) {
  json::value v = json::parse(endpoint_map_text());
  json::value& z = arr(at(v, "certificate"), "endpoints").front();
  set_bracket(z, 1.0, 1.3);
  const check_result r = checked(v);
  BOOST_TEST(r.failed == check_item::zero_existence, r.detail);
  BOOST_TEST(r.detail.find("width included") != std::string::npos, r.detail);
}

// The published values are the file's and the claim's, never the certificate's own list.
BOOST_AUTO_TEST_CASE(published_comparisons_are_derived_from_the_published_values) {
  json::value v = json::parse(section_text());
  json::array& pubs = arr(at(v, "certificate"), "published_checks");
  pubs.pop_back();
  BOOST_TEST(checked(v).failed == check_item::published);
  json::value w = json::parse(section_text());
  at(arr(at(w, "certificate"), "published_checks").front(), "source") = "Section 7";
  BOOST_TEST(checked(w).failed == check_item::published);
  json::value x = json::parse(section_text());
  at(arr(at(x, "certificate"), "endpoints").front(), "correctly_rounded") = "1.18188";
  BOOST_TEST(checked(x).failed == check_item::published);
  // checked against another published values file, the same certificate is refused
  const fs::path f = fs::temp_directory_path() / ("diskcert-published-" + std::to_string(::getpid()) + ".csv");
  std::ofstream(f) << "region,side,printed,source\n1,left,1.18187,a file of one's own\n";
  check_options o;
  o.published_file = f.string();
  BOOST_TEST(check_document(json::parse(section_text()), o).failed == check_item::published);
  fs::remove(f);
}

// Every word a claim report shows beside its certificate is derived from the claim and the verdict.
BOOST_AUTO_TEST_CASE(the_words_of_a_claim_report_are_derived) {
  const std::vector<std::pair<std::string, json::value>> edits = {
      {"claim", "region1-something-else"},
      {"statement", "on the resonance curve of region 1 the motion is stable"},
      {"source", "Section 1"},
      {"verdict_scope", "at the sample points"},
      {"reasons", json::array{"every end is certified"}},
      {"checks", json::array{}},
      {"does_not_prove", json::array{}}};
  for (const auto& [key, value] : edits) {
    json::value v = json::parse(section_text());
    at(v, key) = value;
    BOOST_TEST(checked(v).failed == check_item::verdict, key);
  }
}

// Strict reading: a repeated key is not JSON the checker accepts (exit 2 through the command line),
// an unknown key is a field the checker does not recheck (exit 7).
BOOST_AUTO_TEST_CASE(repeated_and_unknown_keys_are_refused) {
  std::string text = section_text();
  text.insert(1, "\"verdict\": \"certified\", ");
  BOOST_CHECK_THROW(json::parse(text), std::invalid_argument);
  const fs::path f = fs::temp_directory_path() / ("diskcert-dup-" + std::to_string(::getpid()) + ".json");
  std::ofstream(f) << text;
  BOOST_TEST(testing_support::run({"check", f.string()}).code == 2);
  std::ofstream(f) << "{\"answer\": 42}";
  BOOST_TEST(testing_support::run({"check", f.string()}).code == 2);
  fs::remove(f);
  for (const std::string& where : {"", "certificate", "endpoints"}) {
    json::value v = json::parse(section_text());
    json::value* o = where.empty() ? &v : where == "certificate" ? &at(v, "certificate") : &arr(at(v, "certificate"), "endpoints").front();
    o->edit_object()->emplace_back("verified_by_hand", true);
    const check_result r = checked(v);
    BOOST_TEST(r.failed == check_item::unchecked_field, where);
    BOOST_TEST(r.detail.find("verified_by_hand") != std::string::npos, r.detail);
  }
}

// ---- random edits -------------------------------------------------------------------------------

namespace {

// a < b: -1, a = b: 0, a > b: 1, as decimal numbers; 0 when either is not a decimal number.
int compare_decimal_texts(const std::string& a, const std::string& b) {
  mpfr_t x, y;
  mpfr_inits2(1024, x, y, static_cast<mpfr_ptr>(nullptr));
  char *ea = nullptr, *eb = nullptr;
  mpfr_strtofr(x, a.c_str(), &ea, 10, MPFR_RNDN);
  mpfr_strtofr(y, b.c_str(), &eb, 10, MPFR_RNDN);
  const bool ok = !a.empty() && !b.empty() && *ea == '\0' && *eb == '\0' && mpfr_number_p(x) && mpfr_number_p(y);
  const int c = ok ? mpfr_cmp(x, y) : 0;
  mpfr_clears(x, y, static_cast<mpfr_ptr>(nullptr));
  return c < 0 ? -1 : (c > 0 ? 1 : 0);
}

// Where an edit may be accepted: provenance (carried unchecked: the build, the run, timings and the
// search's own history), a precision (the proof is rechecked at the precision stated, and one that
// holds there is true), and a recorded enclosure made wider (still true of the recomputed value: the
// checker requires containment, not equality).
bool provenance_path(const std::string& p) {
  for (const char* k : {"software", "run", "timings", "seconds", "stopped_because", "refinement_steps", "evaluated", "evaluated_in_mpfr", "requested",
                        "start_bits", "cap_bits", "why", "precision_bits"})
    if (p == k || p.rfind(std::string(k) + ".", 0) == 0 || p.rfind(std::string(k) + "[]", 0) == 0 || p.find("." + std::string(k) + ".") != std::string::npos ||
        p.find("." + std::string(k) + "[]") != std::string::npos || p.ends_with("." + std::string(k)))
      return true;
  // the search's note on how a refinement ended; the claim's file name, which is rechecked only where
  // the file can be read (these claims are made in the test, not read from files)
  return p.ends_with("proof.note") || p == "file";
}

struct leaf {
  std::string path;
  json::value* v;
};
void leaves(json::value& v, const std::string& path, std::vector<leaf>& out) {
  if (json::object* o = v.edit_object()) {
    for (auto& [k, m] : *o) leaves(m, path.empty() ? k : path + "." + k, out);
  } else if (json::array* a = v.edit_array()) {
    for (auto& e : *a) leaves(e, path + "[]", out);
    out.push_back({path, &v});  // the array itself (drop or repeat an element)
  } else {
    out.push_back({path, &v});
  }
}

// One edit of the leaf: a digit changed, a boolean flipped, an integer moved, an element dropped or
// repeated.  Returns false when this leaf has nothing to edit.
bool edit(leaf& l, std::mt19937& g) {
  json::value& v = *l.v;
  if (auto b = v.as_bool()) { v = !*b; return true; }
  if (auto i = v.as_integer()) { v = *i + 1; return true; }
  if (const std::string* s = v.as_string()) {
    std::vector<size_t> digits;
    for (size_t k = 0; k < s->size(); ++k)
      if ((*s)[k] >= '0' && (*s)[k] <= '9') digits.push_back(k);
    std::string t = *s;
    if (digits.empty()) t += "!";
    else {
      const size_t k = digits[g() % digits.size()];
      t[k] = static_cast<char>('0' + ((t[k] - '0' + 1 + static_cast<int>(g() % 9)) % 10));
    }
    v = t;
    return true;
  }
  if (json::array* a = v.edit_array()) {
    if (a->empty()) return false;
    if (g() % 2) a->erase(a->begin() + static_cast<long>(g() % a->size()));
    else a->push_back(json::parse(a->at(g() % a->size()).dump()));
    return true;
  }
  return false;
}

// Random edits of a genuine document: each, outside the provenance and the enclosures, must be refused.
void random_edits(const std::string& genuine, int n, unsigned seed) {
  std::mt19937 g(seed);
  int refused = 0, tried = 0;
  while (tried < n) {
    json::value v = json::parse(genuine);
    std::vector<leaf> ls;
    leaves(v, "", ls);
    leaf& l = ls[g() % ls.size()];
    if (provenance_path(l.path)) continue;
    const std::string before = l.v->dump(-1);
    if (!edit(l, g)) continue;
    const bool enclosure_end = l.path.ends_with(".lo") || l.path.ends_with(".hi");
    const check_result r = checked(v);
    ++tried;
    if (!r.ok()) { ++refused; continue; }
    // accepted: only a recorded enclosure's end, made wider, may be
    bool wider = false;
    if (enclosure_end && l.v->as_string() && json::parse(before).as_string()) {
      const std::string now = *l.v->as_string(), was = *json::parse(before).as_string();
      const int c = compare_decimal_texts(now, was);
      wider = l.path.ends_with(".lo") ? c < 0 : c > 0;
    }
    BOOST_TEST(wider, "an edit at " << l.path << " (" << before << " -> " << l.v->dump(-1) << ") was accepted");
  }
  BOOST_TEST_MESSAGE(refused << " of " << tried << " random edits refused");
}

}  // namespace

BOOST_AUTO_TEST_CASE(random_edits_are_refused) {
  random_edits(endpoint_map_text(), 80, 7);
  random_edits(section_text(), 40, 11);
}

// A report checked beside its claim file: the claim text must be the file's (a report cannot quote
// the paper otherwise than its claim file does); away from it, the report rests on its own copy.
BOOST_AUTO_TEST_CASE(the_claim_text_is_the_claim_file_where_it_can_be_read) {
  const fs::path f = fs::temp_directory_path() / ("diskcert-claim-" + std::to_string(::getpid()) + ".claim");
  const std::string text = "claim: endpoint\nregion: 2\nside: left\npublished: 0.61620\nwidth: 1e-20\n";
  std::ofstream(f) << text;
  const std::string genuine = report_text(claim_of(text, f.string()));
  BOOST_TEST(checked(json::parse(genuine)).ok());
  json::value v = json::parse(genuine);
  std::string edited = text;
  edited.replace(edited.find("width: 1e-20"), 12, "width: 2e-20");
  at(v, "claim_text") = edited;
  BOOST_TEST(checked(v).failed == check_item::verdict);
  BOOST_TEST(checked(v).detail.find("is not that of") != std::string::npos);
  fs::remove(f);
  // the file gone: the edited width now differs from the certificate's instead
  BOOST_TEST(checked(v).detail.find("not the one the claim asks for") != std::string::npos);
}

// A printed value the published values file does not list is the claim's own: its report says so beside
// the verdict (a report cannot pass a number of its own off as the paper's), and the checker derives it.
BOOST_AUTO_TEST_CASE(a_claims_own_value_is_said_to_be_its_own) {
  const std::string text = report_text(claim_of("claim: endpoint\nregion: 2\nside: left\npublished: 0.61621\nwidth: 1e-20\n", "not-a-file/own.claim"));
  const json::value v = json::parse(text);
  BOOST_TEST(checked(v).ok());
  const json::array& reasons = *v.find("reasons")->as_array();
  BOOST_TEST(std::any_of(reasons.begin(), reasons.end(), [](const json::value& r) { return r.as_string()->find("0.61621 is the claim's own value") != std::string::npos; }));
  json::value w = json::parse(text);
  at(w, "reasons").edit_array()->pop_back();
  BOOST_TEST(checked(w).failed == check_item::verdict);
}
