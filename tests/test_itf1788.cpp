// IEEE 1788 test vectors (ITF1788, libieeep1788_tests_elem.itl, copied under tests/data/itf1788
// with its licence): for every operation diskcert's interval layer offers, the result must
// CONTAIN the tightest binary64 result the vectors state.  Checked for idouble directly and for
// imp (at 64 and 256 bits) after rounding its result outward to binary64 (an enclosure of the
// exact range, rounded outward, contains the tightest binary64 enclosure).
//
// Scope, stated rather than hidden: diskcert's layer works with non-empty BOUNDED intervals.
// Vectors with an empty input are skipped; vectors with an unbounded input are run and, where
// Boost.Interval rejects them (it throws on NaN bounds, e.g. inf - inf), the rejection is counted,
// never a wrong answer.  A vector whose expected result is empty passes when the operation throws.
#define BOOST_TEST_MODULE itf1788
#include <boost/test/unit_test.hpp>

#include <fstream>
#include <map>
#include <set>
#include <regex>
#include <sstream>

#include "interval/interval.hpp"
#include "test_support_core.hpp"

using namespace diskcert;

namespace {

struct bounds {
  bool empty = false;
  mpfr_t lo, hi;
};

// Parse "[a,b]", "[a]", "[empty]", "[entire]" with a rounded toward rlo and b toward rhi.
bool parse_itl_interval(const std::string& s, mpfr_ptr lo, mpfr_ptr hi, bool& empty, mpfr_rnd_t rlo, mpfr_rnd_t rhi) {
  std::string in = s.substr(1, s.size() - 2);
  empty = false;
  if (in == "empty") { empty = true; return true; }
  if (in == "entire") { mpfr_set_inf(lo, -1); mpfr_set_inf(hi, 1); return true; }
  auto comma = in.find(',');
  std::string a = comma == std::string::npos ? in : in.substr(0, comma);
  std::string b = comma == std::string::npos ? in : in.substr(comma + 1);
  auto conv = [](std::string t, mpfr_ptr out, mpfr_rnd_t r) {  // rounded to out's precision
    t.erase(0, t.find_first_not_of(" "));
    t.erase(t.find_last_not_of(" ") + 1);
    if (t == "infinity" || t == "+infinity") { mpfr_set_inf(out, 1); return true; }
    if (t == "-infinity") { mpfr_set_inf(out, -1); return true; }
    char* end = nullptr;
    mpfr_strtofr(out, t.c_str(), &end, 0, r);
    return end && *end == '\0';
  };
  return conv(a, lo, rlo) && conv(b, hi, rhi);
}

template <class I>
I to_interval(mpfr_srcptr lo, mpfr_srcptr hi) {
  return I(interval_traits<I>::from_mpfr(lo, MPFR_RNDD), interval_traits<I>::from_mpfr(hi, MPFR_RNDU));
}

template <class I>
bool apply(const std::string& op, const std::vector<I>& x, I& r) {
  if (op == "pos") r = x[0];
  else if (op == "neg") r = -x[0];
  else if (op == "add") r = x[0] + x[1];
  else if (op == "sub") r = x[0] - x[1];
  else if (op == "mul") r = x[0] * x[1];
  else if (op == "div") r = x[0] / x[1];
  else if (op == "sqr") r = boost::numeric::square(x[0]);
  else if (op == "sqrt") r = sqrt(x[0]);
  else if (op == "exp") r = exp(x[0]);
  else if (op == "log") r = log(x[0]);
  else if (op == "sin") r = sin(x[0]);
  else if (op == "cos") r = cos(x[0]);
  else if (op == "acos") r = acos(x[0]);
  else if (op == "atan") r = atan(x[0]);
  else if (op == "abs") r = abs(x[0]);
  else return false;
  return true;
}

struct tally {
  int checked = 0, passed = 0, skipped_empty = 0, rejected_unbounded = 0;
  std::map<std::string, int> per_op;
};

template <class I>
tally run_vectors(const std::string& path) {
  std::ifstream f(path);
  BOOST_TEST_REQUIRE(f.good(), "cannot open " << path);
  const std::regex line_re(R"(^\s*([a-zA-Z0-9]+)\s+((?:\[[^\]]*\]\s*)+)=\s*(\[[^\]]*\])\s*;)");
  const std::regex iv_re(R"(\[[^\]]*\])");
  tally t;
  std::string line;
  int lineno = 0;
  while (std::getline(f, line)) {
    ++lineno;
    if (line.find('_') != std::string::npos) continue;  // decorated intervals
    std::smatch m;
    if (!std::regex_search(line, m, line_re)) continue;
    const std::string op = m[1], args = m[2], expect = m[3];
    std::vector<std::string> ins;
    for (auto it = std::sregex_iterator(args.begin(), args.end(), iv_re); it != std::sregex_iterator(); ++it) ins.push_back(it->str());
    testing_support::mp elo(64), ehi(64);
    bool eempty = false;
    if (!parse_itl_interval(expect, elo.v, ehi.v, eempty, MPFR_RNDU, MPFR_RNDD)) continue;
    std::vector<I> xs;
    bool any_empty = false, unbounded = false, ok = true;
    for (const auto& s : ins) {
      testing_support::mp lo(53), hi(53);  // the vectors' inputs are binary64 intervals
      bool e = false;
      if (!parse_itl_interval(s, lo.v, hi.v, e, MPFR_RNDD, MPFR_RNDU)) { ok = false; break; }
      if (e) { any_empty = true; break; }
      if (mpfr_inf_p(lo.v) || mpfr_inf_p(hi.v)) unbounded = true;
      xs.push_back(to_interval<I>(lo.v, hi.v));
    }
    if (!ok) continue;
    static const std::set<std::string> offered = {"pos", "neg", "add", "sub", "mul", "div", "sqr", "sqrt",
                                                  "exp", "log", "sin", "cos", "acos", "atan", "abs"};
    if (!offered.count(op)) continue;
    if (any_empty) { ++t.skipped_empty; continue; }
    ++t.checked;
    ++t.per_op[op];
    I r(0);
    bool threw = false;
    try { apply<I>(op, xs, r); } catch (const std::exception&) { threw = true; }
    if (eempty) { ++t.passed; continue; }  // any answer contains the empty set
    if (threw) {
      BOOST_TEST_REQUIRE(unbounded, path << ":" << lineno << ": " << op << " threw on a bounded input: " << line);
      ++t.rejected_unbounded;
      continue;
    }
    // containment of the expected (tightest) result, after rounding r outward to binary64
    testing_support::mp rlo(4200), rhi(4200);
    interval_traits<I>::to_mpfr(rlo.v, r.lower());
    interval_traits<I>::to_mpfr(rhi.v, r.upper());
    mpfr_set_d(rlo.v, mpfr_get_d(rlo.v, MPFR_RNDD), MPFR_RNDN);  // binary64, overflowing to -inf / +inf
    mpfr_set_d(rhi.v, mpfr_get_d(rhi.v, MPFR_RNDU), MPFR_RNDN);
    const bool contains = mpfr_cmp(rlo.v, elo.v) <= 0 && mpfr_cmp(ehi.v, rhi.v) <= 0;
    BOOST_TEST(contains, path << ":" << lineno << ": " << line << "  got [" << mpfr_get_d(rlo.v, MPFR_RNDD) << ", "
                              << mpfr_get_d(rhi.v, MPFR_RNDU) << "]");
    t.passed += contains;
  }
  return t;
}

std::string vector_file() { return std::string(DISKCERT_TEST_DATA) + "/itf1788/libieeep1788_tests_elem.itl"; }

void report(const char* name, const tally& t) {
  std::ostringstream s;
  s << name << ": " << t.checked << " vectors checked, " << t.passed << " contained the tightest result, "
    << t.rejected_unbounded << " unbounded inputs rejected, " << t.skipped_empty << " with empty input skipped; per op:";
  for (const auto& [op, n] : t.per_op) s << " " << op << "=" << n;
  BOOST_TEST_MESSAGE(s.str());
}

}  // namespace

BOOST_AUTO_TEST_CASE(double_intervals_contain_tightest_results) {
  const tally t = run_vectors<idouble>(vector_file());
  report("idouble", t);
  BOOST_TEST(t.checked > 300);
  BOOST_TEST(t.passed + t.rejected_unbounded == t.checked);
  BOOST_TEST(t.per_op.size() >= 14u);
}

BOOST_AUTO_TEST_CASE(mpfr_intervals_contain_tightest_results) {
  for (int bits : {64, 256}) {
    precision_guard g(bits);
    const tally t = run_vectors<imp>(vector_file());
    report(bits == 64 ? "imp-64" : "imp-256", t);
    BOOST_TEST(t.checked > 300);
    BOOST_TEST(t.passed + t.rejected_unbounded == t.checked);
  }
}
