#include "report/claim_report.hpp"

#include <sstream>

#include "interval/decimal.hpp"
#include "report/enclosure.hpp"
#include "report/provenance.hpp"

namespace diskcert {

const char* limit_kind_text(limit_kind k) {
  switch (k) {
    case limit_kind::rest_of_curve: return "rest_of_curve";
    case limit_kind::beyond_range: return "beyond_range";
    case limit_kind::section_ends: return "section_ends";
    case limit_kind::off_curve: return "off_curve";
    case limit_kind::model: return "model";
    case limit_kind::framework: return "framework";
    case limit_kind::between_samples: return "between_samples";
    case limit_kind::identities: return "identities";
  }
  return "";
}

std::vector<claim_limit> claim_limits(const claim& c) {
  std::vector<claim_limit> v;
  if (c.is_derivation()) {
    v.push_back({limit_kind::between_samples, "anything between the sample points: the agreement is checked at " + std::to_string(c.derivation.points.size()) +
                                                  " points (a, b) and " + std::to_string(c.derivation.v_samples) + " values of v each, not on a continuum"});
    v.push_back({limit_kind::identities, "the algebraic identities behind the closed-form integrands (checked numerically, not symbolically)"});
    return v;
  }
  if (c.kind == claim_kind::plane) {
    v.push_back({limit_kind::beyond_range, "the parameters outside S: |A| > 1 - " + c.eta + " (the strips next to the lines |A| = 1, where delta blows up), b < " +
                                               c.b_min + " and b > " + c.b_max + ", and the excluded boxes at the boundary of S (their area is in the certificate)"});
    v.push_back({limit_kind::off_curve, "the points on the resonance curve A = 0 (the resonance boxes prove delta != 0 next to it): they are decided by "
                                        "the section claims, which certify the curve itself"});
    v.push_back({limit_kind::section_ends, "the points on the dashed curves delta = 0 themselves, where (6.8) does not decide: the sixth-order twist "
                                           "decides them, not this certificate (diskcert dashed --region L: stable along each curve's chain except "
                                           "its crossing with the resonance curve, unstable; doc/higher-order.md, section 5)"});
    v.push_back({limit_kind::model, "the model: every number rests on the paper's reduction (4.4)-(4.7) (the second route through the exact impact map is "
                                    "not used for the plane)"});
    v.push_back({limit_kind::framework, "stability of the full nonlinear motion beyond the paper's framework (first approximation, fourth-order "
                                        "normal form, the Arnold-Moser theorem as the paper applies it)"});
    return v;
  }
  if (c.range_lo.empty())
    v.push_back({limit_kind::rest_of_curve, "the rest of the resonance curve of region " + std::to_string(c.region) +
                                                ": only brackets around the printed ends were refined; that these are the only ends, and the motion "
                                                "between and beyond them, are not checked by this run"});
  else
    v.push_back({limit_kind::beyond_range,
                 range_starts_at_zero(c.range_lo)
                     ? "b > " + c.range_hi + ": nothing is claimed beyond the range (the paper's claim is for every b > 0; the large-b tail is not certified by this release)"
                     : "b outside [" + c.range_lo + ", " + c.range_hi + "]: nothing is claimed beyond the range (the paper's claim is for every b > 0)"});
  if (c.kind == claim_kind::end_stability)
    v.push_back({limit_kind::section_ends, "the criterion itself: the sixth-order test (Delta6 of the impact map's symplectic normal form, "
                                           "doc/higher-order.md) is derived there with a proof sketch and checked on synthetic maps with known "
                                           "answers and by simulation; the published sources it should be compared with (Markeev 2017, Siegel and "
                                           "Moser, Meyer and Schmidt) were not available to this check"});
  else
    v.push_back({limit_kind::section_ends, "stability at the section ends themselves: there |delta| = rho and the fourth-order test (6.9) does not decide; "
                                           "the sixth-order test decides them (claims end_stability, certify --higher-order)"});
  v.push_back({limit_kind::off_curve, "anything off the resonance curves: the verdicts elsewhere in the stability regions ((6.8): delta != 0) "
                                      "are not part of this certificate"});
  // a range beyond map_boxes_from_default: its boxes there are the map route's (certify.hpp)
  const bool map_boxes = !c.range_hi.empty() && parse_interval<idouble>(c.range_hi).upper() > map_boxes_from_default;
  if (c.kind == claim_kind::end_stability)
    v.push_back({limit_kind::model, "the model, in part: the sixth-order verdict rests on the exact impact map of (1.6)-(1.7) alone; the bracket it is "
                                    "computed over is found and proved unique by the paper route (its existence by both routes)"});
  else if (needs_map(c.witnesses))
    v.push_back({limit_kind::model, "the model, in part: the existence of each zero is certified by both routes (the paper's reduction (4.4)-(4.7) "
                                    "and the exact impact map of (1.6)-(1.7)); the search, the uniqueness of each zero and the rounding of its "
                                    "bracket rest on the paper route alone"});
  else
    v.push_back({limit_kind::model, std::string("the model: every number") + (map_boxes ? " below b = 20" : "") +
                                        " rests on the paper's reduction (4.4)-(4.7), which agrees with a derivation from the "
                                        "Hamiltonian (1.6) at sample points (claim perturbed_hamiltonian) but is not proved symbolically; the second "
                                        "route through the exact impact map (witness: both) was not asked for"});
  if (map_boxes)
    v.push_back({limit_kind::model, "the boxes of the curve above b = 20 rest on the exact impact map of (1.6)-(1.7) alone (its normal form "
                                    "enclosed over each box, doc/tails.md): the paper route cannot reach them box by box"});
  v.push_back({limit_kind::framework, "stability of the full nonlinear motion beyond the paper's framework (first approximation, fourth-order "
                                      "normal form (6.1), the Arnold-Moser theorem as the paper applies it)"});
  return v;
}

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
