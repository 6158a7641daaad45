// diskcert certify: the instability sections of one resonance curve, certified.

#include "cli/cli.hpp"
#include "interval/decimal.hpp"
#include "report/certificate.hpp"
#include "util/progress.hpp"

namespace diskcert {

certify_options parse_certify_options(const option_map& o) {
  certify_options c;
  if (!o.has("region")) throw usage_error("--region is required");
  c.region = static_cast<int>(parse_integer(*o.get("region"), 1, 1000, "--region"));
  if (o.has("width")) {
    const std::string w = *o.get("width");
    if (!is_decimal_literal(w)) throw usage_error("--width must be a decimal such as 1e-30, got '" + w + "'");
    c.width = std::stod(w);
    if (!(c.width > 0 && c.width < 1)) throw usage_error("--width must be in (0, 1), got '" + w + "'");
    if (c.width < 1e-300) throw usage_error("--width below 1e-300 is not supported");
  }
  if (o.has("tol")) {
    if (o.has("width")) throw usage_error("give --width W or --tol T (the radius, width = 2 T), not both");
    const std::string t = *o.get("tol");
    if (!is_decimal_literal(t) || !(std::stod(t) > 0 && std::stod(t) < 0.5)) throw usage_error("--tol must be a decimal in (0, 0.5), got '" + t + "'");
    if (std::stod(t) < 1e-300) throw usage_error("--tol below 1e-300 is not supported");
    c.tolerance = t;
    c.width = 2 * std::stod(t);
  }
  if (o.has("range")) {
    const std::string r = *o.get("range");
    const auto comma = r.find(',');
    if (comma == std::string::npos) throw usage_error("--range must be LO,HI, got '" + r + "'");
    c.range_lo = r.substr(0, comma);
    c.range_hi = r.substr(comma + 1);
    if (!is_decimal_literal(c.range_lo) || !is_decimal_literal(c.range_hi)) throw usage_error("--range ends must be decimals, got '" + r + "'");
    const idouble lo = parse_interval<idouble>(c.range_lo), hi = parse_interval<idouble>(c.range_hi);
    if (!(lo.lower() > 0)) throw usage_error("--range must lie in b > 0");
    if (!(hi.lower() > lo.upper())) throw usage_error("--range needs LO < HI");
  }
  if (o.has("endpoints-only")) c.whole_curve = false;
  try {
    c.published = read_published(o.get("published").value_or(default_published_path()));
  } catch (const std::invalid_argument& e) {
    throw usage_error(e.what());
  }
  return c;
}

int cmd_certify(const std::vector<std::string>& args, std::ostream& out) {
  const option_map o(args, {{"region", true}, {"width", true}, {"format", true}, {"range", true}, {"endpoints-only", false}, {"published", true}, {"threads", true}, {"tol", true}});
  const std::string format = o.get("format").value_or("text");
  if (format != "json" && format != "md" && format != "text") throw usage_error("--format must be json, md or text, got '" + format + "'");
  certify_options c = parse_certify_options(o);
  progress_line progress("diskcert certify");
  if (progress.enabled()) c.progress = [&](const std::string& m) { progress(m); };
  c.threads = parse_threads(o);
  const certify_result r = certify_region(c);
  std::string rendered;
  if (format == "json") rendered = certify_json(r).dump() + "\n";
  else if (format == "md") rendered = certify_markdown(r);
  else rendered = certify_text(r);
  out << rendered;
  return 0;
}

}  // namespace diskcert
