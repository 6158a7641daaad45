// The checker on its own (diskcert_check, which links no search and no writer: tests/CMakeLists.txt).
// Every claim report the proofs wrote (DISKCERT_REPORTS_DIR, written by prove_published_claims) is
// rechecked and derived again; the same report with its verdict edited is refused at the verdict.
#define BOOST_TEST_MODULE checker_alone
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <memory>
#include <filesystem>
#include <string>
#include <vector>

#include "check/checker.hpp"
#include "json/json.hpp"
#include "util/input.hpp"

namespace fs = std::filesystem;
using namespace diskcert;

namespace {

std::vector<std::string> claim_reports() {
  const char* dir = std::getenv("DISKCERT_REPORTS_DIR");
  BOOST_REQUIRE_MESSAGE(dir, "DISKCERT_REPORTS_DIR is not set (ctest sets it to the folder prove_published_claims writes)");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".json" && name != "index.json" && name.find(".boxes.") == std::string::npos) files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_claim_report_of_the_proofs_is_rechecked_by_the_checker_alone) {
  const std::vector<std::string> files = claim_reports();
  BOOST_REQUIRE_GE(files.size(), 10u);
  std::map<std::string, std::shared_ptr<const certify_result>> cache;
  for (const std::string& f : files) {
    check_options o;
    o.threads = 2;
    o.cache = &cache;
    o.directory = fs::path(f).parent_path().string();
    const check_result r = check_file(f, o);
    BOOST_TEST_INFO(f << ": " << check_item_text(r.failed) << " " << r.detail);
    BOOST_CHECK(r.ok());
    BOOST_CHECK(!r.verdict.empty());
  }
}

BOOST_AUTO_TEST_CASE(a_claim_report_with_its_verdict_edited_is_refused_by_the_checker_alone) {
  const std::vector<std::string> files = claim_reports();
  BOOST_REQUIRE(!files.empty());
  const std::string f = files.front();
  json::value v = json::parse(*try_read_text_file(f));
  json::value* verdict = v.edit("verdict");
  BOOST_REQUIRE(verdict && verdict->as_string());
  *verdict = json::value(*verdict->as_string() == "refuted" ? "certified" : "refuted");
  check_options o;
  o.directory = fs::path(f).parent_path().string();
  const check_result r = check_document(v, o);
  BOOST_CHECK(r.failed == check_item::verdict || r.failed == check_item::derived);
}
