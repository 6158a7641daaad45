#include "report/report_summary.hpp"

#include <mpfr.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "verify/curve_certificate.hpp"
#include "records/enclosure.hpp"
#include "json/json.hpp"
#include "util/input.hpp"
#include "report/report_index.hpp"

namespace fs = std::filesystem;

namespace diskcert {

namespace {

std::string str(const json::value& v, const std::string& key) {
  const json::value* f = v.find(key);
  return f && f->as_string() ? *f->as_string() : "";
}
std::optional<bool> flag(const json::value& v, const std::string& key) {
  const json::value* f = v.find(key);
  return f ? f->as_bool() : std::nullopt;
}
const char* yes_no(const std::optional<bool>& b) { return !b ? "undecided" : (*b ? "yes" : "no"); }

// A bracket given by exact hexadecimal ends, to 16 digits rounded outward, common digits once.
std::string bracket_of(const json::value& ex) {
  mp_real lo = mp_real::with_precision(512), hi = mp_real::with_precision(512);
  if (mpfr_set_str(lo.get(), str(ex, "lo").c_str(), 16, MPFR_RNDD) != 0 || mpfr_set_str(hi.get(), str(ex, "hi").c_str(), 16, MPFR_RNDU) != 0) return "?";
  return common_digits(decimal_down(lo, 16), decimal_up(hi, 16));
}

void add_once(std::vector<std::string>& v, const std::string& s) {
  if (std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
}

void read_one(const json::value& doc, report_summary& s, std::set<std::string>& seen) {
  const std::optional<claim_outcome> verdict = claim_outcome_of(str(doc, "verdict"));
  const std::string statement = str(doc, "statement");
  add_once(verdict == claim_outcome::certified ? s.certified : verdict == claim_outcome::refuted ? s.refuted : s.undecided, statement + " (`" + str(doc, "claim") + "`)");
  const json::value* cert = doc.find("certificate");
  const long region = cert && cert->find("region") && cert->find("region")->as_integer() ? *cert->find("region")->as_integer() : 0;
  if (const json::value* n = doc.find("does_not_prove"); n && n->as_array())
    for (const auto& l : *n->as_array()) {
      const std::optional<limit_kind> kind = limit_kind_of(str(l, "kind"));
      if (kind == limit_kind::beyond_range) s.whole_range_regions.insert(region);
      s.limits.push_back({region, kind, str(l, "text"), str(doc, "claim")});
    }
  const json::value* pubs = cert ? cert->find("published_checks") : nullptr;
  if (!pubs || !pubs->as_array()) return;
  for (const auto& p : *pubs->as_array()) {
    const std::string key = std::to_string(region) + str(p, "side") + str(p, "printed");
    const json::value* ex = p.find("endpoint_b_exact");
    if (seen.count(key) || !ex || ex->is_null()) continue;
    seen.insert(key);
    // the endpoint with these exact ends: is it unique in its bracket, or only known to exist?
    bool unique = false;
    if (const json::value* eps = cert->find("endpoints"); eps && eps->as_array())
      for (const auto& e : *eps->as_array())
        if (const json::value* be = e.find("b_exact"); be && str(*be, "lo") == str(*ex, "lo") && str(*be, "hi") == str(*ex, "hi"))
          unique = e.find("unique") && e.find("unique")->as_bool().value_or(false);
    s.ends.push_back({region, str(p, "side"), str(p, "printed"), bracket_of(*ex) + (unique ? "" : " (existence only)"), str(p, "correctly_rounded"),
                      flag(p, "published_correctly_rounded"), flag(p, "published_inside_section")});
  }
}

}  // namespace

report_summary read_summary(const std::string& dir, const std::vector<std::string>& claims) {
  report_summary s;
  std::set<std::string> seen;
  for (const auto& name : claims) {
    const std::optional<std::string> text = try_read_text_file((fs::path(dir) / (name + ".json")).string());
    if (!text) continue;  // missing
    try {
      const json::value doc = json::parse(*text);
      if (doc.find("claim_text")) read_one(doc, s, seen);
    } catch (const std::exception&) {
      continue;  // missing or not a claim report
    }
  }
  std::sort(s.ends.begin(), s.ends.end(), [](const summary_end& a, const summary_end& b) { return std::tie(a.region, a.side) < std::tie(b.region, b.side); });
  // a region's "rest of the curve" is not a limit of the folder when a whole-range claim of that region is in it
  std::map<std::string, std::vector<std::string>> claims_of;  // each item's claims
  for (const auto& l : s.limits)
    if (!(l.kind == limit_kind::rest_of_curve && s.whole_range_regions.count(l.region))) {
      add_once(s.not_proved, l.text);
      add_once(claims_of[l.text], l.claim);
    }
  for (const auto& t : s.not_proved) {
    auto g = std::find_if(s.not_proved_by_claim.begin(), s.not_proved_by_claim.end(), [&](const auto& x) { return x.claims == claims_of[t]; });
    if (g == s.not_proved_by_claim.end()) g = s.not_proved_by_claim.insert(g, {claims_of[t], {}});
    g->texts.push_back(t);
  }
  std::map<long, int> inside;
  for (const auto& e : s.ends) inside[e.region] += e.inside_section.value_or(false) ? 1 : 0;
  for (const auto& [r, n] : inside)
    if (n == 2) s.inner_regions.push_back(r);
  return s;
}

std::string summary_markdown(const report_summary& s) {
  std::ostringstream md;
  md << "## Summary\n\n";
  if (!s.ends.empty()) {
    md << "| region | end | printed | certified (existence and uniqueness proved unless marked) | certified, rounded to the printed digits | printed correctly rounded? | printed value inside the certified section? |\n"
          "|---|---|---|---|---|---|---|\n";
    for (const auto& e : s.ends)
      md << "| " << e.region << " | " << e.side << " | " << md_cell(e.printed) << " | " << md_cell(e.certified) << " | " << md_cell(e.rounded) << " | "
         << md_cell(yes_no(e.published_correctly_rounded)) << " | " << md_cell(yes_no(e.inside_section)) << " |\n";
    md << "\n";
    if (!s.inner_regions.empty()) {
      md << "**Finding:** in region" << (s.inner_regions.size() > 1 ? "s" : "");
      for (size_t i = 0; i < s.inner_regions.size(); ++i) md << (i ? (i + 1 == s.inner_regions.size() ? " and " : ", ") : " ") << s.inner_regions[i];
      md << " both printed ends lie inside the certified instability section: the printed sections are inner approximations "
            "(the printed left ends are a little too large, the right ends a little too small), not the correctly rounded ends.\n\n";
    }
  }
  const auto list = [&](const char* title, const std::vector<std::string>& v) {
    if (v.empty()) return;
    md << "**" << title << "**\n\n";
    for (const auto& x : v) md << "- " << x << "\n";
    md << "\n";
  };
  list("Certified", s.certified);
  list("Refuted (the certificate contradicts the printed statement)", s.refuted);
  list("Undecided", s.undecided);
  if (!s.not_proved_by_claim.empty()) {
    md << "> **What these certificates do not prove**, claim by claim (each item once; every claim's page has its whole list)\n";
    for (const auto& g : s.not_proved_by_claim) {
      md << ">\n> **" << (g.claims.size() == 1 ? "Claim" : "Claims");
      for (size_t i = 0; i < g.claims.size(); ++i) md << (i ? ", " : " ") << "[" << g.claims[i] << "](" << g.claims[i] << ".md)";
      md << "**:\n>\n";
      for (const auto& x : g.texts) md << "> - " << x << "\n";
    }
    md << "\n";
  }
  return md.str();
}

}  // namespace diskcert
