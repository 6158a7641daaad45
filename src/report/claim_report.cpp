#include "report/claim_report.hpp"

#include <sstream>

#include "interval/decimal.hpp"
#include "records/enclosure.hpp"
#include "records/provenance.hpp"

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

namespace {
// The paper's equations a claim of this kind rests on.
const char* paper_equations(claim_kind k) {
  switch (k) {
    case claim_kind::endpoint:
    case claim_kind::section:
    case claim_kind::delta_zero_inside_section: return "(5.3) (the resonance curves), (6.3)-(6.7) (delta, d, e) and the test (6.9)";
    case claim_kind::end_stability: return "(5.3), (6.9) (undecided at the ends, |delta| = rho) and the sixth-order test of doc/higher-order.md";
    case claim_kind::plane: return "(5.4) (the region borders |A| = 1), (6.3) and the test (6.8) off the resonance curves";
    case claim_kind::perturbed_hamiltonian: return "(1.6) (the model) and (4.4)-(4.7) (the Hamiltonian of perturbed motion)";
    case claim_kind::series_3_4: return "(3.4) (the series of the change of variables that simplifies the boundary conditions, Section 3)";
  }
  return "";
}
}  // namespace

std::string claim_report_markdown(const claim& c, const claim_verdict& v, const std::string& certificate_md) {
  std::ostringstream md;
  md << "# Claim `" << c.name << "`: " << v.said() << "\n\n**Statement (" << (c.kind == claim_kind::end_stability ? "diskcert's, where the paper is silent"
                                                                                 : c.kind == claim_kind::plane ? "the paper's sentence, on the set the claim states" : "as printed")
     << "):** " << claim_statement(c) << ".\n\n";
  md << "**Paper:** *" << paper_title << "*" << (c.source.empty() ? "" : ", " + c.source) << "; equations " << paper_equations(c.kind) << ".\n\n";
  md << "**Verdict:** " << v.said() << ": ";
  for (const auto& s : v.reasons) md << s << ". ";
  md << "\n\n> **What this does not prove**\n>\n";
  for (const auto& l : claim_limits(c)) md << "> - " << l.text << "\n";
  md << "\nClaim file `" << c.file << "`:\n\n```\n" << c.text << "```\n\n" << demoted(certificate_md);
  md << "\n" << provenance_markdown() << "- Recheck: `diskcert check " << c.name << ".json`\n";
  return md.str();
}

}  // namespace diskcert
