// diskcert plane: the plane of one stability region certified box by box (plane/plane.hpp).
#include <filesystem>

#include "cli/cli.hpp"
#include "interval/decimal.hpp"
#include "model/first_approximation.hpp"
#include "report/plane_report.hpp"
#include "report/svg_plot.hpp"
#include "util/input.hpp"

namespace diskcert {

int cmd_plane(const std::vector<std::string>& args, std::ostream& out) {
  const option_map o(args, {{"region", true}, {"eta", true}, {"b-min", true}, {"b-max", true}, {"threads", true}, {"format", true},
                            {"out", true}, {"max-boxes", true}});
  if (!o.has("region")) throw usage_error("--region L is required");
  plane_options po;
  po.region = static_cast<int>(parse_integer(*o.get("region"), 1, 1000, "--region"));
  // each decimal checked, then enclosed from its string and rounded so that S only grows (eta and b_min
  // down, b_max up): the certified set contains the one asked for
  const auto enclosed = [&](const char* key, const char* fallback, double lo, double hi) {
    const std::string text = o.get(key).value_or(fallback);
    parse_decimal(text, lo, hi, std::string("--") + key);
    return parse_interval<idouble>(text);
  };
  po.eta = enclosed("eta", "1e-3", 0x1p-40, 0.5).lower();
  po.b_min = enclosed("b-min", "1e-3", 1e-12, 1e6).lower();
  po.b_max = enclosed("b-max", "20", 1e-12, 1e6).upper();
  if (!(po.b_min < po.b_max)) throw usage_error("--b-min must be below --b-max");
  po.threads = parse_threads(o);
  po.bnb.max_boxes = parse_integer(o.get("max-boxes").value_or("4000000"), 1, 1000000000, "--max-boxes");
  const std::string format = o.get("format").value_or("text");
  if (format != "text" && format != "json") throw usage_error("--format must be text or json, got '" + format + "'");
  const plane_result r = plane_certify(po);
  if (o.has("out")) {
    const std::string dir = *o.get("out");
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw io_error("cannot create " + dir + ": " + ec.message());
    write_file_atomically(dir + "/plane_region" + std::to_string(po.region) + ".json", plane_json(r, true).dump() + "\n");
  }
  out << (format == "json" ? plane_json(r, false).dump() + "\n" : plane_text(r));
  return r.certified ? 0 : 5;
}

}  // namespace diskcert
