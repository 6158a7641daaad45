// The report folder: Markdown pages as HTML (escaped, tables, quote boxes, links to the HTML pages),
// a folder that stands on its own (every link of every page resolves inside it), the summary's
// comparison of certified and printed ends, and the provenance and limits of each certificate.
#define BOOST_TEST_MODULE report
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <fstream>
#include <regex>
#include <sstream>

#include "interval/decimal.hpp"
#include "records/enclosure.hpp"
#include "json/json.hpp"
#include "report/markdown_html.hpp"
#include "report/report_summary.hpp"
#include "test_support.hpp"

using namespace diskcert;
using testing_support::run;
namespace fs = std::filesystem;

namespace {
std::string read(const fs::path& p) { return testing_support::file_text(p.string()); }
}  // namespace

BOOST_AUTO_TEST_CASE(markdown_pages_become_escaped_html) {
  const std::string h = markdown_html("# Title <x>\n\nA | b & `c<d`\n\n| k | v |\n|---|---|\n| a\\|b | [page](other.md) |\n\n> **box**\n>\n> - item\n\n"
                                      "```\n<raw> & code\n```\n- [site](https://example.org/x.md)\n",
                                      "T");
  BOOST_TEST(h.find("<meta charset=\"utf-8\">") != std::string::npos);
  BOOST_TEST(h.find("<h1>Title &lt;x&gt;</h1>") != std::string::npos, h);
  BOOST_TEST(h.find("<code>c&lt;d</code>") != std::string::npos);
  BOOST_TEST(h.find("<td>a|b</td>") != std::string::npos, h);                    // an escaped bar stays in its cell
  BOOST_TEST(h.find("href=\"other.html\"") != std::string::npos);               // relative .md links go to the HTML page
  BOOST_TEST(h.find("href=\"https://example.org/x.md\"") != std::string::npos);  // others are kept
  BOOST_TEST(h.find("<blockquote>") != std::string::npos);
  BOOST_TEST(h.find("<li>item</li>") != std::string::npos);
  BOOST_TEST(h.find("&lt;raw&gt; &amp; code") != std::string::npos);
  BOOST_TEST(h.find("<raw>") == std::string::npos);  // nothing passes through unescaped
}

BOOST_AUTO_TEST_CASE(a_report_folder_stands_on_its_own) {
  const fs::path d = fs::temp_directory_path() / ("diskcert-report-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  std::ofstream(d / "r1.claim") << "claim: endpoint\nregion: 1\nside: left\npublished: 1.18188\nwidth: 1e-20\n";
  std::ofstream(d / "r1r.claim") << "claim: endpoint\nregion: 1\nside: right\npublished: 1.26758\nwidth: 1e-20\n";
  const auto p = run({"prove", (d / "r1.claim").string(), (d / "r1r.claim").string(), "--out", (d / "rep").string(), "--threads", "1"});
  BOOST_TEST_REQUIRE(p.code == 0, p.err);
  // every href and src of every HTML page resolves inside the folder
  const std::regex ref("(href|src)=\"([^\"#:]+)\"");
  int links = 0;
  for (const auto& e : fs::recursive_directory_iterator(d / "rep")) {
    if (e.path().extension() != ".html") continue;
    const std::string page = read(e.path());
    for (auto it = std::sregex_iterator(page.begin(), page.end(), ref); it != std::sregex_iterator(); ++it, ++links)
      BOOST_TEST(fs::exists(e.path().parent_path() / (*it)[2].str()), e.path().filename().string() << " links " << (*it)[2].str());
  }
  BOOST_TEST(links > 5);
  BOOST_TEST(fs::exists(d / "rep" / "r1.html"));
  // the summary: both printed ends of region 1 inside the certified section (an inner approximation),
  // neither correctly rounded
  const report_summary s = read_summary((d / "rep").string(), {"r1", "r1r"});
  BOOST_TEST_REQUIRE(s.ends.size() == 2u);
  for (const auto& e : s.ends) {
    BOOST_TEST((e.inside_section && *e.inside_section));
    BOOST_TEST((e.published_correctly_rounded && !*e.published_correctly_rounded));
  }
  BOOST_TEST((s.inner_regions == std::vector<long>{1}));
  BOOST_TEST(read(d / "rep" / "index.html").find("inner approximations") != std::string::npos);
  // which paper: its title in the index and, with the section and equations, on every claim page
  const std::string title = "An investigation of the stability of the periodic motion of a rigid body when there are collisions with a horizontal plane";
  BOOST_TEST(read(d / "rep" / "index.html").find(title) != std::string::npos);
  for (const char* page : {"r1.md", "r1r.html"}) {
    BOOST_TEST(read(d / "rep" / page).find(title) != std::string::npos, page);
    BOOST_TEST(read(d / "rep" / page).find("(6.9)") != std::string::npos, page);
  }
  // provenance and limits in the certificate
  const json::value j = json::parse(read(d / "rep" / "r1.json"));
  const json::value* run_info = j.find("certificate")->find("run");
  BOOST_TEST_REQUIRE(run_info);
  BOOST_TEST(run_info->find("utc")->as_string()->size() == 20u);
  BOOST_TEST((j.find("does_not_prove") && !j.find("does_not_prove")->as_array()->empty()));
  BOOST_TEST(*j.find("does_not_prove")->as_array()->front().find("kind")->as_string() == "rest_of_curve");
  fs::remove_all(d);
}

namespace {
// "1.18[187, 191]e-1" back to its two ends "1.18187e-1", "1.18191e-1" (the reading the format promises).
std::pair<std::string, std::string> expand(const std::string& c) {
  const size_t open = c.find('['), comma = c.find(", "), close = c.find(']');
  const std::string head = c.substr(0, open), tail = c.substr(close + 1), exp = tail.empty() ? "e0" : tail;
  return {head + c.substr(open + 1, comma - open - 1) + exp, head + c.substr(comma + 2, close - comma - 2) + exp};
}
}  // namespace

// The common-digit form is the same pair of decimals: expanded again it gives the very ends (so a
// printed enclosure stays the outward one); ends in different decades stay "[lo, hi]".
BOOST_AUTO_TEST_CASE(common_digits_print_the_same_ends) {
  std::mt19937_64 rng(testing_support::test_seed() + 77);
  for (int i = 0; i < 2000; ++i) {
    const double x = std::uniform_real_distribution<double>(-1e3, 1e3)(rng), w = std::ldexp(1.0, -static_cast<int>(rng() % 50));
    const idouble v(x, x + w * std::fabs(x));
    const int digits = 5 + static_cast<int>(rng() % 25);
    const std::string lo = format_lower(v, digits), hi = format_upper(v, digits), c = common_digits(lo, hi);
    if (lo == hi) { BOOST_TEST(c == lo); continue; }
    if (c.front() == '[') { BOOST_TEST(c == "[" + lo + ", " + hi + "]"); continue; }
    const auto [l, h] = expand(c);
    testing_support::mp a(300), b(300), la(300), hb(300);
    mpfr_set_str(a.v, l.c_str(), 10, MPFR_RNDN);
    mpfr_set_str(la.v, lo.c_str(), 10, MPFR_RNDN);
    mpfr_set_str(b.v, h.c_str(), 10, MPFR_RNDN);
    mpfr_set_str(hb.v, hi.c_str(), 10, MPFR_RNDN);
    BOOST_TEST(mpfr_equal_p(a.v, la.v), c << " vs " << lo);
    BOOST_TEST(mpfr_equal_p(b.v, hb.v), c << " vs " << hi);
  }
  BOOST_TEST(common_digits("-2.5737006e-1", "-2.5737001e-1") == "-2.573700[6, 1]e-1");
}

// The summary of a folder: a region's "rest of the curve" limit is dropped when a whole-range claim of
// that region is in the folder, kept otherwise; an endpoint not proved unique is marked.
BOOST_AUTO_TEST_CASE(the_summary_reads_limits_and_uniqueness) {
  const fs::path d = fs::temp_directory_path() / ("diskcert-summary-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  const auto report = [&](const std::string& name, long region, const std::string& kind, bool unique) {
    std::ofstream(d / (name + ".json")) << "{\"claim\": \"" << name << "\", \"claim_text\": \"x\", \"statement\": \"s " << name
                                        << "\", \"verdict\": \"certified\", \"does_not_prove\": [{\"kind\": \"" << kind << "\", \"text\": \"" << kind << " "
                                        << region << "\"}], \"certificate\": {\"region\": " << region
                                        << ", \"endpoints\": [{\"b_exact\": {\"lo\": \"0x1p+0\", \"hi\": \"0x1.0000000000001p+0\"}, \"unique\": "
                                        << (unique ? "true" : "false") << "}], \"published_checks\": [{\"printed\": \"1.0\", \"side\": \"left\", "
                                        << "\"endpoint_b_exact\": {\"lo\": \"0x1p+0\", \"hi\": \"0x1.0000000000001p+0\"}, \"correctly_rounded\": \"1.0\", "
                                        << "\"published_correctly_rounded\": true, \"published_inside_section\": true}]}}";
  };
  report("a", 1, "rest_of_curve", true);
  report("b", 1, "beyond_range", true);
  report("c", 2, "rest_of_curve", false);
  const report_summary s = read_summary(d.string(), {"a", "b", "c"});
  const auto has = [&](const std::string& t) { return std::find(s.not_proved.begin(), s.not_proved.end(), t) != s.not_proved.end(); };
  BOOST_TEST(!has("rest_of_curve 1"));
  BOOST_TEST(has("rest_of_curve 2"));
  BOOST_TEST(has("beyond_range 1"));
  BOOST_TEST_REQUIRE(s.ends.size() == 2u);
  BOOST_TEST(s.ends[0].certified.find("existence only") == std::string::npos);
  BOOST_TEST(s.ends[1].certified.find("existence only") != std::string::npos);
  // the limits grouped by claim, each item once: c and e share theirs (one group), b has its own
  report("e", 2, "rest_of_curve", true);
  const report_summary g = read_summary(d.string(), {"a", "b", "c", "e"});
  BOOST_TEST_REQUIRE(g.not_proved_by_claim.size() == 2u);
  BOOST_TEST((g.not_proved_by_claim[0].claims == std::vector<std::string>{"b"}));
  BOOST_TEST((g.not_proved_by_claim[1].claims == std::vector<std::string>{"c", "e"}));
  BOOST_TEST((g.not_proved_by_claim[1].texts == std::vector<std::string>{"rest_of_curve 2"}));
  const std::string md = summary_markdown(g);
  BOOST_TEST(md.find("> **Claims [c](c.md), [e](e.md)**:") != std::string::npos, md);
  BOOST_TEST(md.find("rest_of_curve 2") == md.rfind("rest_of_curve 2"));  // once
  fs::remove_all(d);
}

namespace {
// The cells of a Markdown table row: split at every '|' not escaped as "\|".
size_t cell_count(const std::string& row) {
  size_t n = 0;
  for (size_t i = 0; i < row.size(); ++i) {
    if (row[i] == '\\' && i + 1 < row.size() && row[i + 1] == '|') { ++i; continue; }
    if (row[i] == '|') ++n;
  }
  return n;
}
// The table rows of a Markdown text (outside code blocks) with another number of cells than their
// table's header row, each with its line number.
std::vector<std::string> broken_table_rows(const std::string& md) {
  std::vector<std::string> broken;
  std::istringstream in(md);
  std::string line;
  size_t header = 0;
  bool code = false;
  for (int no = 1; std::getline(in, line); ++no) {
    if (line.rfind("```", 0) == 0) code = !code;
    if (code || line.rfind("|", 0) != 0) {
      header = 0;
      continue;
    }
    if (header == 0) header = cell_count(line);
    else if (cell_count(line) != header) broken.push_back(std::to_string(no) + ": " + line);
  }
  return broken;
}
}  // namespace

BOOST_AUTO_TEST_CASE(a_bar_in_a_markdown_table_cell_is_escaped) {
  BOOST_TEST(broken_table_rows("| a | b |\n|---|---|\n| \\|A\\| | 1 |\n").empty());
  BOOST_TEST(broken_table_rows("| a | b |\n|---|---|\n| |A| | 1 |\n").size() == 1u);  // the check itself can fail
  // generated pages whose cells say |A| or |delta|: a plane certificate, the summary of the ends
  const auto p = run({"plane", "--region", "1", "--b-min", "0.3", "--b-max", "0.31", "--format", "md"});
  BOOST_TEST_REQUIRE(p.code == 0);
  BOOST_TEST(p.out.find("\\|A\\|") != std::string::npos);
  for (const auto& b : broken_table_rows(p.out)) BOOST_TEST(b.empty(), "plane --format md: " << b);
  report_summary s;
  s.ends.push_back({1, "left", "1.18188", "[1.1|8187, 1.18188]", "1.18187", "no", "|yes|"});
  for (const auto& b : broken_table_rows(summary_markdown(s))) BOOST_TEST(b.empty(), "summary: " << b);
  // the hand-written and committed pages of the source tree
  const fs::path src = DISKCERT_SOURCE_DIR;
  std::vector<fs::path> pages = {src / "README.md"};
  for (const char* d : {"doc", "data/benchmarks"})
    for (const auto& e : fs::directory_iterator(src / d))
      if (e.path().extension() == ".md") pages.push_back(e.path());
  for (const auto& f : pages)
    for (const auto& b : broken_table_rows(read(f))) BOOST_TEST(b.empty(), f.string() << ":" << b);
}

BOOST_AUTO_TEST_CASE(numbers_for_people_are_the_decimals_as_stated_and_stay_outward) {
  const double eta_down = std::nextafter(1e-3, 0.0);  // 1e-3 enclosed from below, as plane encloses eta
  BOOST_TEST(decimal_for_people(0.3, MPFR_RNDU) == "0.3");
  BOOST_TEST(decimal_for_people(20.0, MPFR_RNDD) == "20");
  BOOST_TEST(decimal_for_people(1.5, MPFR_RNDD) == "1.5");
  BOOST_TEST(decimal_for_people(0.25, MPFR_RNDD) == "0.25");  // not 0.2: within one ulp of x
  BOOST_TEST(decimal_for_people(eta_down, MPFR_RNDU) == "0.001");
  BOOST_TEST(decimal_for_people(1e-9, MPFR_RNDD) == "1e-9");  // the double of 1e-9 lies above it: rounded up it needs 17 digits
  BOOST_TEST(decimal_for_people(1e-9, MPFR_RNDU) == "1.0000000000000001e-9");
  BOOST_TEST(decimal_for_people(-0.3, MPFR_RNDD) == "-0.3");
  // outward: d >= x rounded up, d <= x rounded down, for values that are no short decimal
  for (const double x : {0.11044661672861171, 1.5692623460070119, std::nextafter(0.3, 1.0), 2.0 / 3.0, 1e300 / 3}) {
    testing_support::mp v(64), d(4000);
    mpfr_set_d(v.v, x, MPFR_RNDN);
    mpfr_set_str(d.v, decimal_for_people(x, MPFR_RNDU).c_str(), 10, MPFR_RNDD);
    BOOST_TEST(mpfr_cmp(d.v, v.v) >= 0, x);
    mpfr_set_str(d.v, decimal_for_people(x, MPFR_RNDD).c_str(), 10, MPFR_RNDU);
    BOOST_TEST(mpfr_cmp(d.v, v.v) <= 0, x);
  }
  // a plane page states its set as asked for; its JSON keeps the machine digits
  const auto p = run({"plane", "--region", "1", "--b-min", "0.3", "--b-max", "0.31", "--format", "md"});
  BOOST_TEST(p.out.find("with eta <= 0.001, b_min <= 0.3, b_max >= 0.31 ") != std::string::npos, p.out.substr(0, 600));
  const auto j = run({"plane", "--region", "1", "--b-min", "0.3", "--b-max", "0.31", "--format", "json"});
  BOOST_TEST(j.out.find("2.9999999999999998") != std::string::npos);
}
