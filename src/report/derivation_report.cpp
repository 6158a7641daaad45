#include "report/derivation_report.hpp"

#include <sstream>

#include "records/enclosure.hpp"
#include "records/provenance.hpp"
#include "report/report_index.hpp"

namespace diskcert {

std::string derivation_markdown(const derivation_result& r) {
  std::ostringstream md;
  md << "## Derivation of (4.4)-(4.7) and the linear theory, checked from (1.6)\n\n"
     << "Method: truncated Taylor jets in (x1, x2, r) (weights 1, 1, 2, up to weighted degree 4) with interval coefficients, "
     << r.arithmetic << " at " << r.options.precision_bits << " bits. Chain: (1.6) with alpha = omega2, beta = 0, units m = R = omega2 = 1 "
     << "(g = b/4, h = a^2 b/8); action I by (2.8); q from (3.3) (solved in jets); p, p_zeta by (3.2); (4.1) with J^(2/3); (4.3) "
     << "with valency 4 and time omega2 t.\n\n"
     << "Sample points (a, b): ";
  for (size_t i = 0; i < r.options.points.size(); ++i) md << (i ? ", " : "") << "(" << r.options.points[i].first << ", " << r.options.points[i].second << ")";
  md << "; v = pi 2k/" << r.options.v_samples << ", k = 0.." << r.options.v_samples - 1 << ". Tolerance on every scaled discrepancy: "
     << r.options.tolerance << ".\n\n"
     << "A check **agrees** when every enclosure of (derived - printed)/S is within the tolerance, **disagrees** when one excludes 0 "
     << "(the printed formula is certainly wrong there), and is **undecided** otherwise. Agreement is rigorous at the sample points; "
     << "it is not a symbolic proof of the identity.\n\n"
     << "Result: " << r.agrees << " agree, " << r.disagrees << " disagree, " << r.undecided << " undecided.\n\n"
     << "| group | quantity | compared with | verdict | samples | max scaled discrepancy (upper bound) | note |\n|---|---|---|---|---|---|---|\n";
  for (const auto& c : r.checks) {
    const std::string d = format_upper(idouble(c.max_discrepancy), 3);  // an upper bound, printed rounded up
    md << "| " << derivation_group_text(c.group) << " | " << md_cell(c.name) << " | " << md_cell(c.printed) << " | **" << check_outcome_text(c.verdict) << "** | " << c.samples << " | " << d << " | "
       << md_cell(c.note) << " |\n";
  }
  bool any = false;
  for (const auto& c : r.checks)
    if (c.verdict != check_outcome::agrees) {
      if (!any) md << "\nWhere a check does not agree (at its worst point):\n\n";
      any = true;
      md << "- " << c.name << " at " << c.worst_point << ": derived " << c.derived_at_worst << ", printed " << c.printed_at_worst << "\n";
    }
  for (const auto& s : r.skipped) md << "\nSkipped: " << s << "\n";
  md << "\nTime: ";
  for (const auto& [s, t] : r.step_seconds) md << s << " " << t << " s; ";
  md << "total " << r.seconds << " s.\n";
  return md.str();
}

}  // namespace diskcert
