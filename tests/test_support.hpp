#pragma once
// Helpers shared by the tests: those of test_support_core.hpp, and the ones that call the library above
// the foundation (a certificate of region 1, the paper route on a curve, the command line in-process).
#include <mpfr.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "test_support_core.hpp"
#include "certify/certify.hpp"
#include "model/point_eval.hpp"
#include "cli/cli.hpp"
#include "interval/interval.hpp"
#include "model/evaluate.hpp"
#include "proof/claim.hpp"

// Typed outcomes printed by their names in test messages.
namespace diskcert {
inline std::ostream& operator<<(std::ostream& o, stability s) { return o << (s == stability::not_asked ? "not_asked" : stability_text(s)); }
inline std::ostream& operator<<(std::ostream& o, claim_outcome c) { return o << claim_outcome_text(c); }
}  // namespace diskcert

namespace testing_support {

// The whole resonance curve of region 1 on [lo, hi] (default [1.0, 1.4]: one section, one crossing,
// the published ends), zeros to width 1e-20: the certificate several suites examine.
inline diskcert::certify_result certify_region_1(const char* lo = "1.0", const char* hi = "1.4") {
  diskcert::certify_options o;
  o.region = 1;
  o.range_lo = lo;
  o.range_hi = hi;
  o.width = 1e-20;
  o.published = diskcert::read_published(diskcert::default_published_path());
  return diskcert::certify_region(o);
}

// The paper route at the point of the resonance curve of region l at the decimal b, in double intervals.
inline diskcert::evaluation<diskcert::idouble> paper_on_curve(int l, const std::string& b) {
  diskcert::point_request r;
  r.region = l;
  r.b_text = b;
  return diskcert::evaluate_request<diskcert::idouble>(r);
}

// Runs the command line in-process.
struct run_result {
  int code;
  std::string out, err;
};
inline run_result run(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = diskcert::run_cli(args, out, err);
  return {code, out.str(), err.str()};
}

}  // namespace testing_support
