// The report folder: Markdown pages as HTML (escaped, tables, quote boxes, links to the HTML pages),
// a folder that stands on its own (every link of every page resolves inside it), the summary's
// comparison of certified and printed ends, and the provenance and limits of each certificate.
#define BOOST_TEST_MODULE report
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "report/json.hpp"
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
  const report_summary s = read_summary((d / "rep").string());
  BOOST_TEST_REQUIRE(s.ends.size() == 2u);
  for (const auto& e : s.ends) {
    BOOST_TEST(e.inside_section == "yes");
    BOOST_TEST(e.correctly_rounded == "no");
  }
  BOOST_TEST((s.inner_regions == std::vector<long>{1}));
  BOOST_TEST(read(d / "rep" / "index.html").find("inner approximations") != std::string::npos);
  // provenance and limits in the certificate
  const json::value j = json::parse(read(d / "rep" / "r1.json"));
  const json::value* run_info = j.find("certificate")->find("run");
  BOOST_TEST_REQUIRE(run_info);
  BOOST_TEST(run_info->find("utc")->as_string()->size() == 20u);
  BOOST_TEST((j.find("does_not_prove") && !j.find("does_not_prove")->as_array()->empty()));
  BOOST_TEST(*j.find("does_not_prove")->as_array()->front().find("kind")->as_string() == "rest_of_curve");
  fs::remove_all(d);
}
