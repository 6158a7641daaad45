// diskcert plane: the plane of one stability region certified box by box (plane/plane.hpp).
#include <filesystem>

#include "cli/cli.hpp"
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
  po.eta = parse_decimal(o.get("eta").value_or("1e-3"), 0x1p-40, 0.5, "--eta");
  po.b_min = parse_decimal(o.get("b-min").value_or("1e-3"), 1e-12, 1e6, "--b-min");
  po.b_max = parse_decimal(o.get("b-max").value_or("20"), 1e-12, 1e6, "--b-max");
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
