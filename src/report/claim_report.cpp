#include "report/claim_report.hpp"

#include <mpfr.h>

#include <sstream>

#include "diskcert_version.hpp"
#include "report/enclosure.hpp"

namespace diskcert {

json::value claim_report_json(const claim& c, const claim_verdict& v, const json::value& certificate) {
  json::array reasons, checks;
  for (const auto& s : v.reasons) reasons.push_back(s);
  for (const auto& k : v.checks) checks.push_back(json::object{{"check", k.what}, {"result", k.result}});
  return json::object{{"claim", c.name},
                      {"file", c.file},
                      {"claim_text", c.text},
                      {"statement", claim_statement(c)},
                      {"source", c.source},
                      {"verdict", claim_outcome_text(v.outcome)},
                      {"verdict_scope", v.scope.empty() ? json::value(nullptr) : json::value(v.scope)},
                      {"reasons", reasons},
                      {"checks", checks},
                      {"certificate", certificate}};
}

std::string claim_report_markdown(const claim& c, const claim_verdict& v, const std::string& certificate_md) {
  std::ostringstream md;
  md << "# Claim `" << c.name << "`: " << v.said() << "\n\n**Statement (as printed):** " << claim_statement(c) << ".\n\n";
  if (!c.source.empty()) md << "**Source:** " << c.source << "\n\n";
  md << "**Verdict:** " << v.said() << ": ";
  for (const auto& s : v.reasons) md << s << ". ";
  md << "\n\nClaim file `" << c.file << "`:\n\n```\n" << c.text << "```\n\n" << certificate_md;
  md << "\nSoftware: diskcert " << DISKCERT_VERSION << " (commit " << DISKCERT_GIT_COMMIT << ", tree " << DISKCERT_GIT_TREE << "), g++ " << __VERSION__
     << ", " << DISKCERT_BUILD_TYPE << " build, flags " << DISKCERT_CXX_FLAGS << ", MPFR " << mpfr_get_version() << ".\n";
  return md.str();
}

}  // namespace diskcert
