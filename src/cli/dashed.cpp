// diskcert dashed: the delta = 0 curve of one region decided box by box beyond fourth order
// (dashed/dashed.hpp), with its special points; the certificate as text, Markdown or JSON, and with
// --out DIR as DIR/dashed_regionL.json and .md.
#include <cmath>
#include <filesystem>
#include <system_error>

#include "cli/cli.hpp"
#include "dashed/dashed.hpp"
#include "report/dashed_report.hpp"
#include "util/input.hpp"
#include "util/progress.hpp"
#include "util/output.hpp"

namespace diskcert {

int cmd_dashed(const std::vector<std::string>& args, std::ostream& out) {
  const option_map o(args, {{"region", true}, {"format", true}, {"threads", true}, {"cells", true}, {"b-max", true}, {"max-depth", true}, {"out", true}, {"digits", true}});
  apply_digits(o);
  if (!o.has("region")) throw usage_error("dashed: --region L is required");
  dashed_options d;
  d.region = static_cast<int>(parse_integer(*o.get("region"), 1, 12, "--region (this release follows the delta = 0 curves of regions 1 to 12)"));
  const output_format format = format_option(o, std::array{output_format::json, output_format::md, output_format::text}, output_format::text);
  d.threads = parse_threads(o);
  d.cells = static_cast<int>(parse_integer(o.get("cells").value_or("160"), 4, 4096, "--cells"));
  d.b_max = parse_decimal(o.get("b-max").value_or("2.5"), 0.1, std::nextafter(20.0, 21.0), "--b-max");
  d.max_depth = static_cast<int>(parse_integer(o.get("max-depth").value_or("24"), 0, 60, "--max-depth"));
  if (o.has("out")) prepare_output_dir(*o.get("out"));  // a folder that cannot be written fails before the work
  progress_line progress("diskcert dashed");
  if (progress.enabled()) d.progress = [&](const std::string& m) { progress(m); };
  const dashed_result r = follow_dashed(d);
  progress.clear();
  const std::string name = "dashed_region" + std::to_string(d.region);
  if (o.has("out")) {
    write_into(*o.get("out"), name + ".json", dashed_json(r).dump(-1) + "\n");
    write_into(*o.get("out"), name + ".md", dashed_markdown(r));
  }
  if (format == output_format::json) out << dashed_json(r).dump() << "\n";
  else if (format == output_format::md) out << dashed_markdown(r);
  else out << dashed_text(r);
  return r.verdict_along_curve == stability::stable ? 0 : 5;
}

}  // namespace diskcert
