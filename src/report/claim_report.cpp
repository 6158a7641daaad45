#include "report/claim_report.hpp"

#include <sstream>

#include "interval/decimal.hpp"
#include "report/enclosure.hpp"
#include "report/provenance.hpp"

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
                      {"does_not_prove", [&] {
                         json::array a;
                         for (const auto& l : claim_limits(c)) a.push_back(json::object{{"kind", limit_kind_text(l.kind)}, {"text", l.text}});
                         return a;
                       }()},
                      {"certificate", certificate}};
}

// Markdown headings one level down (the certificate's page is a part of the claim's page: one title).
std::string demoted(const std::string& md) {
  std::istringstream in(md);
  std::string out;
  bool code = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("```", 0) == 0) code = !code;
    out += (!code && line.rfind("#", 0) == 0 ? "#" : "") + line + "\n";
  }
  return out;
}

std::string claim_report_markdown(const claim& c, const claim_verdict& v, const std::string& certificate_md) {
  std::ostringstream md;
  md << "# Claim `" << c.name << "`: " << v.said() << "\n\n**Statement (" << (c.kind == claim_kind::end_stability ? "diskcert's, where the paper is silent"
                                                                                 : c.kind == claim_kind::plane ? "the paper's sentence, on the set the claim states" : "as printed")
     << "):** " << claim_statement(c) << ".\n\n";
  if (!c.source.empty()) md << "**Source:** " << c.source << "\n\n";
  md << "**Verdict:** " << v.said() << ": ";
  for (const auto& s : v.reasons) md << s << ". ";
  md << "\n\n> **What this does not prove**\n>\n";
  for (const auto& l : claim_limits(c)) md << "> - " << l.text << "\n";
  md << "\nClaim file `" << c.file << "`:\n\n```\n" << c.text << "```\n\n" << demoted(certificate_md);
  md << "\n" << provenance_markdown() << "- Recheck: `diskcert check " << c.name << ".json`\n";
  return md.str();
}

}  // namespace diskcert
