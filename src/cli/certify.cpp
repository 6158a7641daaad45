// diskcert certify: the instability sections of one resonance curve, certified.

#include "certify/certify.hpp"
#include "cli/cli.hpp"
#include "records/provenance.hpp"
#include <algorithm>
#include <limits>
#include <tuple>

#include "interval/decimal.hpp"
#include "model/first_approximation.hpp"
#include "report/certificate.hpp"
#include "util/progress.hpp"

namespace diskcert {

certify_options parse_certify_options(const option_map& o) {
  certify_options c;
  if (!o.has("region")) throw usage_error("--region is required");
  c.region = static_cast<int>(parse_integer(*o.get("region"), 1, max_region, "--region"));
  if (o.has("width")) c.width = parse_decimal(*o.get("width"), 1e-300, 1, "--width");
  if (o.has("tol")) {
    if (o.has("width")) throw usage_error("give --width W or --tol T (the radius, width = 2 T), not both");
    c.tolerance = *o.get("tol");
    c.width = 2 * parse_decimal(c.tolerance, 1e-300, 0.5, "--tol");
  }
  if (o.has("range")) {
    const std::string r = *o.get("range");
    const auto comma = r.find(',');
    if (comma == std::string::npos) throw usage_error("--range must be LO,HI, got '" + r + "'");
    std::tie(c.range_lo, c.range_hi) = parse_b_range(r.substr(0, comma), r.substr(comma + 1), "--range", 1e300, true, true);
  }
  if (o.has("endpoints-only")) c.whole_curve = false;
  if (choice_option(o, "large-b-route", std::array{box_route::map, box_route::paper}, box_route_text, box_route::map) == box_route::paper)
    c.map_boxes_from = std::numeric_limits<double>::infinity();
  if (o.has("map-boxes-from")) {
    if (o.has("large-b-route")) throw usage_error("give --map-boxes-from B or --large-b-route, not both");
    // a choice of route, not a bound: the double nearest B (the certificate records it exactly)
    c.map_boxes_from = parse_decimal(*o.get("map-boxes-from"), 0, 1e300, "--map-boxes-from");
  }
  c.higher_order = o.has("higher-order");
  if (o.has("witness")) {
    const auto w = witness_of(*o.get("witness"));
    if (!w) throw usage_error("--witness must be paper, map or both, got '" + *o.get("witness") + "'");
    c.witnesses = *w;
  }
  try {
    c.published = read_published(o.get("published").value_or(default_published_path()));
  } catch (const std::invalid_argument& e) {
    throw usage_error(e.what());
  }
  if (!c.whole_curve && std::none_of(c.published.begin(), c.published.end(), [&](const published_endpoint& p) { return p.region == c.region; }))
    throw usage_error("--endpoints-only: nothing to certify, the published values file " + o.get("published").value_or(default_published_path()) +
                      " has no value for region " + std::to_string(c.region));
  return c;
}

namespace {
// 0 when what was asked is certified; 5 (undecided) when the whole curve was asked for and is not
// certified (an undecided box, tail or cover: the output says "NOT certified" and why).
int certify_exit_code(const certify_result& r) { return r.whole_curve && !r.whole_curve_certified ? 5 : 0; }
}  // namespace

int cmd_certify(const std::vector<std::string>& args, std::ostream& out) {
  const option_map o(args, {{"region", true}, {"width", true}, {"format", true}, {"range", true}, {"endpoints-only", false}, {"published", true}, {"threads", true}, {"tol", true}, {"digits", true}, {"witness", true}, {"higher-order", false}, {"large-b-route", true}, {"map-boxes-from", true}});
  apply_digits(o);
  const output_format format = format_option(o, std::array{output_format::json, output_format::md, output_format::text}, output_format::text);
  certify_options c = parse_certify_options(o);
  progress_line progress("diskcert certify");
  if (progress.enabled()) c.progress = [&](const std::string& m) { progress(m); };
  c.threads = parse_threads(o);
  const certify_result r = certify_region(c);
  progress.clear();
  std::string rendered;
  if (format == output_format::json) rendered = certify_json(r).dump() + "\n";
  else if (format == output_format::md) rendered = certify_markdown(r) + "\n" + provenance_markdown();
  else rendered = certify_text(r);
  out << rendered;
  return certify_exit_code(r);
}

}  // namespace diskcert
