#include "cli/cli.hpp"
#include "records/enclosure.hpp"
#include "report/svg_plot.hpp"
#include "util/parallel.hpp"

#include <mpfr.h>

#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <algorithm>
#include <filesystem>

#include "diskcert_version.hpp"
#include "util/input.hpp"
#include "util/output.hpp"
#include "interval/decimal.hpp"
#include "interval/selftest.hpp"

namespace diskcert {

option_map::option_map(const std::vector<std::string>& args, const std::map<std::string, bool>& allowed) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0) throw usage_error("unexpected argument '" + a + "'");
    std::string name = a.substr(2), val;
    bool inline_val = false;
    if (const auto eq = name.find('='); eq != std::string::npos) { val = name.substr(eq + 1); name = name.substr(0, eq); inline_val = true; }
    const auto it = allowed.find(name);
    if (it == allowed.end()) {
      std::vector<std::string> names;
      for (const auto& [n, v] : allowed) names.push_back(n);
      const std::string near = nearest_name(name, names);
      throw usage_error("unknown option '--" + name + "'" + (near.empty() ? "" : " (did you mean '--" + near + "'?)"));
    }
    if (values_.count(name)) throw usage_error("option '--" + name + "' given twice");
    if (it->second && !inline_val) {
      if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0) throw usage_error("--" + name + " needs a value");
      val = args[++i];
    }
    values_[name] = val;
  }
}

std::optional<std::string> option_map::get(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

void apply_digits(const option_map& o) {
  if (o.has("digits")) display_digits() = static_cast<int>(parse_integer(*o.get("digits"), 1, 1000, "--digits"));
}

void write_into(const std::string& dir, const std::string& name, const std::string& text) {
  prepare_output_dir(dir);
  write_output_file(dir + "/" + name, text);
}

int parse_threads(const option_map& o) {
  return static_cast<int>(parse_integer(o.get("threads").value_or(std::to_string(default_threads())), 1, 256, "--threads"));
}

namespace {

// A command's help: its name ("plane merge" for a sub-command), what it does in one line (listed by
// diskcert --help; empty for a sub-command, listed in its parent's help), and its usage with every option.
struct help_entry {
  std::string name, summary, text;
};

// Each command's usage: every option with its default and units.
const std::vector<help_entry>& command_help() {
  static const std::vector<help_entry> help = {
      {"eval", "rigorous enclosures and the verdict at one point (a, b)",
       "diskcert eval --region L --b B | --a A --b B [options]\n"
       "  rigorous enclosures of a, A, |A|, lambda, kappa, c20, c11, c02, delta, d, e, rho and the verdict at one point\n"
       "  --region L          a point of the resonance curve of region L (1..100000) ...\n"
       "  --a A               ... or any point (a > 0, dimensionless); its region follows from a\n"
       "  --b B               b > 0 (dimensionless): a decimal, X+-R or [LO,HI]; required\n"
       "  --prec BITS         MPFR intervals at 64..4096 bits (default: double intervals)\n"
       "  --tol T             raise the precision until every radius asked for is <= T (T > 0)\n"
       "  --only LIST         compute only these quantities (comma-separated names above) and what they need\n"
       "  --format text|json  default text\n"
       "  --digits N          significant digits of enclosures in text and Markdown, 1..1000, rounded outward\n"
       "                      (default: every digit the precision carries; JSON always keeps the full ends)\n"
       "  --route R           paper (default): the paper's reduction and quadrature; map: the exact impact map of\n"
       "                      (1.6)-(1.7) and its normal form (a, A, |A|, lambda, delta, rho); both: both, with\n"
       "                      routes_agree (disjoint enclosures are a defect: exit 4); scaled (--region only; the\n"
       "                      default there for b > 1e6): the impact map in eps = 1/(ab) and scaled coordinates,\n"
       "                      accurate at any b, with delta/(ab)^2 and rho/(ab)^2, and the direct map route beside\n"
       "                      it where that evaluates the point (routes_agree)\n"},
      {"certify", "certified ends of the instability sections of one resonance curve",
       "diskcert certify --region L [options]\n"
       "  certified ends of the instability sections of the resonance curve of region L (1..100000)\n"
       "  --range LO,HI       the b-range of the whole-curve check (default 0.05,20); LO = 0: the small-b tail (0, b1] by\n"
       "                      a Taylor form at b = 0, then boxes on [b1, HI]; HI = inf: boxes to max(LO, 20), then the\n"
       "                      large-b tail [max(LO, 20), inf) by the scaled map in eps = 1/(ab) (doc/tails.md)\n"
       "  --large-b-route R   who decides the boxes above b = 20: map (default; the exact impact map's normal form over\n"
       "                      each box, signs only) or paper (the paper route's centred forms, slow beyond b ~ 1000)\n"
       "  --map-boxes-from B  the map route decides the boxes from b = B on (the double nearest B; default 20): far\n"
       "                      cheaper than the paper route beyond the sections, whose zeros must lie below B\n"
       "  --width W           width of every certified zero's bracket, 1e-300 < W < 1 (default 1e-30)\n"
       "  --tol T             the same as --width 2T\n"
       "  --endpoints-only    only brackets around the published values (no whole-curve check)\n"
       "  --witness W         whose sign change proves each zero exists: paper (default), map (the exact impact\n"
       "                      map's normal form) or both; the search and uniqueness are the paper route's\n"
       "  --higher-order      decide each section end by the sixth-order test (Delta6 of the map's Lie normal form)\n"
       "  --published FILE    published values (default data/published_sections.csv)\n"
       "  --threads N         1..256 (default: every core; the result does not depend on it)\n"
       "  --format text|md|json  default text\n"
       "  --digits N          significant digits of enclosures in text and Markdown, 1..1000, rounded outward\n"
       "                      (default: every digit the precision carries; JSON always keeps the full ends)\n"},
      {"prove", "rerun the paper's claims (proofs/), write and recheck a certificate per claim (the main job)",
       "diskcert prove DIR|FILE.claim... [options]\n"
       "  rerun every claim (DIR/*.claim or the files given), write a certificate per claim, recheck them\n"
       "  --out REPORTS       output folder (default reports)\n"
       "  --published FILE    published values (default data/published_sections.csv); a claim may state its own\n"
       "  --threads N         1..256 (default: every core)\n"
       "  --digits N          significant digits of enclosures in text and Markdown, 1..1000, rounded outward\n"
       "                      (default: every digit the precision carries; JSON always keeps the full ends)\n"
       "  exit 0 every claim decided, 5 some undecided, 2 a malformed claim file (file:line), 4 a verification failure\n"},
      {"check", "recheck certificates from their JSON files alone (the separate checker)",
       "diskcert check FILE.json...|DIR [--threads N] [--published FILE]\n"
       "  recheck certificates from their JSON alone (claim reports; certify, derive, eval, physical JSON; diagram.json);\n"
       "  every conclusion is derived again from what is re-proved and must be the one stated; a field the checker\n"
       "  neither rechecks nor derives is refused (only provenance: software, run, timings, is carried unchecked)\n"
       "  DIR: every *.json but index.json (a plane claim's *.boxes.json is checked through its claim report)\n"
       "  --published FILE    the published values certify certificates must compare (default data/published_sections.csv)\n"
       "  exit 0 every item holds, 7 an item fails (named), 2 a file that cannot be read, is not JSON (a key repeated\n"
       "  in one object included) or is of no certificate kind diskcert writes\n"},
      {"simulate", "numerical evidence (not a proof): the impact map iterated from small tilts",
       "diskcert simulate --region L --b B [options] | diskcert simulate --region L --sweep LO,HI[,N] [options]\n"
       "  numerical evidence, not a proof: the exact impact map iterated in double precision from small tilts\n"
       "  --sweep LO,HI[,N]   N values of b (default 21) evenly on [LO, HI] along the resonance curve: the growth\n"
       "                      factor of each (with --out: sweep.csv, sweep.svg with the published ends marked)\n"
       "  --threads N         for --sweep: 1..256 (default: every core)\n"
       "  --a A               the point (a, b) (default: the resonance curve of region L at b)\n"
       "  --amplitude E       initial |(x1, x2)|, 1e-12..0.5 (default 0.01)\n"
       "  --iterates N        bounces per orbit, 1..1e8 (default 10000)\n"
       "  --directions K      initial directions, 1..1000 (default 24)\n"
       "  --out DIR           also write simulation.csv, simulation.svg, simulation.json\n"
       "  --format text|json  default text\n"},
      {"plane", "the plane of one region certified box by box (stable, resonance, delta = 0 curve)",
       "diskcert plane --region L [options] | diskcert plane merge DIR [--out FILE] [--format text|json|md]\n"
       "  the plane of region L certified box by box on S = {|A| <= 1 - eta, b_min <= b <= b_max}: each box outside S,\n"
       "  stable (delta != 0), resonance (delta != 0, A = 0 may meet it), zero_curve (one zero of delta on each vertical\n"
       "  line), excluded (meets the boundary of S) or undecided; double intervals\n"
       "  --region L          1..1000 (this release; not 1..100000 as certify: a plane's boxes cost quadrature nodes in\n"
       "                      proportion to l, region 1 with the defaults takes minutes, and beyond 1000 it is not measured)\n"
       "  --eta E             default 1e-3\n"
       "  --b-min B, --b-max B  default 1e-3 and 20\n"
       "  --max-boxes N       work limit, boxes evaluated per column (default 4000000)\n"
       "  --threads N         1..256 (default: every core; the boxes do not depend on it)\n"
       "  --tiles N --tile I  compute tile I (0..N-1) of N alone, into DIR/plane_regionL_tileIofN.json (needs --out)\n"
       "  --out DIR           also write DIR/plane_regionL.json with every box and the enclosures that decide it,\n"
       "                      and DIR/plane_regionL.svg (the boxes by kind, the certified-stable area shaded)\n"
       "  --format text|json|md  default text\n"
       "  mpirun -n K diskcert plane --region L [--tiles N] [--out DIR] ...: the N tiles (default 32) handed out over\n"
       "                      MPI (built when Open MPI is found), merged as plane merge does; one thread per process\n"
       "  exit 0 certified (no box undecided, every delta = 0 chain a graph), 5 undecided, 2 bad input\n"
       "  diskcert plane merge --help: merging the tiles\n"},
      {"plane merge", "",
       "diskcert plane merge DIR [--out FILE] [--format text|json|md]\n"
       "  the tile certificates in DIR (plane --tiles N --tile I --out DIR) checked to be one complete tile set whose\n"
       "  boxes tile the rectangle exactly, chains joined across tiles, merged into one plane certificate\n"
       "  --out FILE          write the merged certificate there (default: DIR/plane_regionL.json and .svg)\n"
       "  --format text|json|md  default text\n"
       "  exit 0 certified, 5 undecided, 7 refused (the reason on standard output), 2 bad input\n"},
      {"table", "CSV of enclosures along one resonance curve",
       "diskcert table --region L [options]\n"
       "  CSV of enclosures of a, |A|, lambda, delta, rho along the resonance curve of region L\n"
       "  --points N          2..100000 rows, b spaced logarithmically (default 60)\n"
       "  --range LO,HI       b-range (default 0.05,20)\n"
       "  --out FILE          write there (default: standard output)\n"
       "  --threads N         1..256 (default: every core; the file does not depend on it)\n"},
      {"derive", "the paper's Hamiltonian (4.4)-(4.7) and (3.4) re-derived from the model (1.6) at sample points",
       "diskcert derive [options]\n"
       "  check (4.4)-(4.7), (3.4), (4.1) and the linear theory from the Hamiltonian (1.6) at sample points\n"
       "  --points 'A B; ...' sample points (default: two in each of regions 1-3)\n"
       "  --samples N         v samples per flight, 1..4096 (default 16)\n"
       "  --prec BITS         53 (double intervals) or 64..4096 (default 128)\n"
       "  --tol T             tolerance on every scaled discrepancy, 0 < T < 1 (default 1e-25)\n"
       "  --format md|json    default md\n"},
      {"diagram", "the paper's Fig. 3 redrawn from certified box chains",
       "diskcert diagram [options]\n"
       "  Fig. 3 from certified box chains: diagram.svg (+ diagram.png with rsvg-convert), diagram_boxes.csv, diagram.md\n"
       "  --regions L         regions 1..L drawn, L <= 12 (the figure's scale: beyond, the regions are thinner than a\n"
       "                      line; default 3)\n"
       "  --b-max B           0.1 < B <= 20 (default 2.5)\n"
       "  --cells N           a-cells per curve, 4..4096 (default 160)\n"
       "  --out DIR           default reports\n"
       "  --threads N         1..256 (default: every core)\n"
       "  --plane DIR         shade the stable boxes of every plane certificate in DIR (a plane claim's NAME.boxes.json,\n"
       "                      plane --out's plane_regionL.json; tiles are left to their merged certificate)\n"},
      {"regions", "the resonance curves of regions L1..L2, each on b in (0, inf): a table of certificates",
       "diskcert regions --from L1 --to L2 [options] | diskcert regions merge DIR [--format F] [--threads N]\n"
       "  for each region L of L1..L2, its resonance curve on the whole of b in (0, inf) as certify --range 0,inf\n"
       "  --higher-order certifies it (the boxes by the map route from b = 4/L on): the sections, their ends (existence and\n"
       "  uniqueness), the delta = 0 crossing, the sixth-order verdict at each end; one regions certificate holding\n"
       "  every region's certificates, whose rows diskcert check derives again\n"
       "  --from L1 --to L2   1 <= L1 <= L2 <= 100000\n"
       "  --width W           width of every certified zero's bracket, 1e-300 < W < 1 (default 1e-30)\n"
       "  --dashed            also follow each region's dashed curve delta = 0 with its special points (dashed; regions\n"
       "                      1-12, the dashed curves this release follows)\n"
       "  --threads N         1..256 (default: every core; the certificate does not depend on it)\n"
       "  --tiles N --tile I  tile I (0..N-1) alone: regions L1+I, L1+I+N, ..., into DIR/regions_L1-L2_tileIofN.json\n"
       "                      (needs --out); regions merge DIR rechecks a complete set of tiles and merges them\n"
       "  --out DIR           also write DIR/regions_L1-L2.json (the certificate), .md, .csv and .svg (b_L, b_R and the\n"
       "                      width against L)\n"
       "  --format text|md|json|csv  default text\n"
       "  --digits N          significant digits of the brackets in text and Markdown, rounded outward\n"
       "  mpirun -n K diskcert regions --from L1 --to L2 ...: one tile per region (or --tiles N) handed out over MPI\n"
       "                      (built when Open MPI is found), merged as regions merge does; one thread per process\n"
       "  exit 0 every region certified (and every dashed curve followed stable), 5 undecided, 2 bad input,\n"
       "       7 a tile refused by regions merge\n"},
      {"dashed", "one delta = 0 curve decided beyond fourth order, with its special points",
       "diskcert dashed --region L [options]\n"
       "  the delta = 0 curve of region L (the diagram's chain) decided box by box beyond fourth order: stable where the\n"
       "  sixth-order twist beta2 != 0, and its special points (crossing, 1:6, 1:3, beta2_zero) located with existence\n"
       "  and uniqueness and decided by their own criteria (doc/higher-order.md, section 5)\n"
       "  --region L          1..12 (this release; not 1..100000 as certify: the chain and its boxes are set for the first\n"
       "                      regions, which they decide at the defaults for L = 1..3; from L = 4 on boxes or special\n"
       "                      points are left undecided, data/benchmarks/regions.md)\n"
       "  --format text|md|json  default text\n"
       "  --out DIR           also write DIR/dashed_regionL.json and .md\n"
       "  --cells N           a-cells of the chain, 4..4096 (default 160)   --b-max B  0.1 < B <= 20 (default 2.5)\n"
       "  --max-depth N       bisections of a chain box, 0..60 (default 24)\n"
       "  --threads N         1..256 (default: every core; the result does not depend on it)\n"
       "  exit 0 stable along the curve (every box decided, every special point located), 5 undecided, 2 bad input\n"},
      {"physical", "a disk in SI units: its (a, b), verdict and certificate",
       "diskcert physical --radius R --spin W --axis vertical|horizontal --height H [options]\n"
       "  a disk in SI units: (a, b) by (4.8), the verdict, its certificate and the nearest flagged points\n"
       "  --radius R          disk radius, m            --spin W    angular velocity, rad/s\n"
       "  --height H          bounce height, m          --axis      vertical|horizontal spin axis\n"
       "  --g G               m/s^2 (default 9.80665)   --prec BITS 64..4096 (default 128)\n"
       "  --format text|json  default text\n"
       "  --digits N          significant digits of enclosures in text and Markdown, 1..1000, rounded outward\n"
       "                      (default: every digit the precision carries; JSON always keeps the full ends)\n"},
      {"bench", "timings: one evaluation, the six endpoints, precision ladder, extreme cases",
       "diskcert bench [--repeat N] [--arith all|double|mpfr]   median time and radius of one (delta, rho) evaluation\n"
       "diskcert bench certify [--repeat N]                     the six published endpoints, width 1e-30\n"
       "diskcert bench error [--out DIR] [--repeat N] [--threads N] [--max-bits B]   precision ladder, CSV + SVG\n"
       "diskcert bench extremes [--out DIR] [--threads N]       the extreme and stiff cases as a table\n"
       "  diskcert bench certify|error|extremes --help: each one's options\n"},
      {"bench certify", "",
       "diskcert bench certify [--repeat N]\n"
       "  wall time to certify the six published endpoints of regions 1-3 (width <= 1e-30, existence and uniqueness)\n"
       "  --repeat N          runs of each, 1..1000 (default 3), the median printed\n"},
      {"bench error", "",
       "diskcert bench error [--out DIR] [--repeat N] [--threads N] [--max-bits B]\n"
       "  radius of delta and rho, and width of an endpoint bracket, against wall time, up a ladder of precisions\n"
       "  --out DIR           write DIR/error_vs_time.csv and .svg (default reports/bench)\n"
       "  --repeat N          runs of each rung, 1..1000 (default 5), the median taken\n"
       "  --threads N         1..256 (default: every core)\n"
       "  --max-bits B        the top of the ladder 53, 64, 128, ..., 4096 bits, 53..4096 (default 1024)\n"},
      {"bench extremes", "",
       "diskcert bench extremes [--out DIR] [--threads N]\n"
       "  the extreme cases (b -> 0, b -> infinity, high regions, the borders |A| = 1 and a = l pi/2, thick boxes) as a table\n"
       "  --out DIR           write DIR/extremes.md and .csv (default reports/bench)\n"
       "  --threads N         1..256 (default: every core)\n"},
      {"version", "version, commit, compiler, flags, MPFR", "diskcert version | --version | -V   version, commit, tree state, compiler, build type, flags, MPFR\n"}};
  return help;
}

std::string usage() {
  std::string s = "usage: diskcert COMMAND [options]\n\ncommands:\n";
  for (const auto& h : command_help())
    if (!h.summary.empty()) s += "  " + h.name + std::string(10 - std::min<size_t>(h.name.size(), 9), ' ') + h.summary + "\n";
  s += "\nEach command's usage and options: diskcert COMMAND --help (also diskcert plane merge --help, diskcert bench error --help).\n"
       "exit codes: 0 success, 2 bad input or usage, 3 the rounding self-test failed, 4 a verification failure,\n"
       "            5 undecided (a claim, curve, box or check not decided; or a work limit: outside this release),\n"
       "            6 an input/output error, 7 a certificate item fails (check, plane merge)\n";
  return s;
}

std::string version_text() {
  return std::string("diskcert ") + DISKCERT_VERSION + "\ncommit " + DISKCERT_GIT_COMMIT + " (tree " + DISKCERT_GIT_TREE + " when configured)\n" +
         "compiler g++ " + __VERSION__ + "\nbuild " + DISKCERT_BUILD_TYPE + ", flags " + DISKCERT_CXX_FLAGS + "\nMPFR " + mpfr_get_version() + "\n";
}

// Whether args ask for help (--help or -h first or last, or `diskcert help CMD`), and whose: the
// sub-command's ("plane merge") where its name follows the command, else the command's; nullptr if none.
const help_entry* asked_help(const std::string& cmd, const std::vector<std::string>& rest) {
  const auto is_help = [](const std::string& a) { return a == "--help" || a == "-h"; };
  if (rest.empty() || !(is_help(rest.front()) || is_help(rest.back()))) return nullptr;
  const help_entry* found = nullptr;
  for (const auto& h : command_help()) {
    if (h.name == cmd && !found) found = &h;
    if (rest.size() > 1 && h.name == cmd + " " + rest.front()) return &h;
  }
  return found;
}

// Edit distance, for "did you mean".
size_t distance(const std::string& a, const std::string& b) {
  std::vector<size_t> d(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t prev = d[0];
    d[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cur = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = cur;
    }
  }
  return d[b.size()];
}

}  // namespace

std::string nearest_name(const std::string& given, const std::vector<std::string>& names) {
  std::string best;
  size_t bd = 3;  // suggest only close names
  for (const auto& n : names)
    if (const size_t dd = distance(given, n); dd < bd) { bd = dd; best = n; }
  return best;
}

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.size() > 1 && args[0] == "help") {  // diskcert help CMD [SUB]: the same as diskcert CMD [SUB] --help
    std::vector<std::string> asked(args.begin() + 1, args.end());
    asked.push_back("--help");
    return run_cli(asked, out, err);
  }
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    (args.empty() ? err : out) << usage();
    return args.empty() ? 2 : 0;
  }
  const std::string cmd = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (cmd == "version" || cmd == "--version" || cmd == "-V") {
    out << version_text();
    return 0;
  }
  if (const help_entry* h = asked_help(cmd, rest)) {
    out << h->text;
    return 0;
  }
  const std::string failure = rounding_self_test();
  if (!failure.empty()) {
    err << "diskcert: rounding self-test failed, refusing to certify: " << failure << "\n";
    return 3;
  }
  try {
    if (cmd == "eval") return cmd_eval(rest, out);
    if (cmd == "bench") return cmd_bench(rest, out);
    if (cmd == "certify") return cmd_certify(rest, out);
    if (cmd == "prove") return cmd_prove(rest, out, err);
    if (cmd == "table") return cmd_table(rest, out);
    if (cmd == "derive") return cmd_derive(rest, out);
    if (cmd == "diagram") return cmd_diagram(rest, out);
    if (cmd == "dashed") return cmd_dashed(rest, out);
    if (cmd == "regions") return cmd_regions(rest, out);
    if (cmd == "physical") return cmd_physical(rest, out);
    if (cmd == "check") return cmd_check(rest, out);
    if (cmd == "simulate") return cmd_simulate(rest, out);
    if (cmd == "plane") return cmd_plane(rest, out);
    std::vector<std::string> names;
    for (const auto& h : command_help())
      if (!h.summary.empty()) names.push_back(h.name);
    const std::string near = nearest_name(cmd, names);
    throw usage_error("unknown command '" + cmd + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)") + "; try diskcert --help");
  } catch (const usage_error& e) {
    err << "diskcert " << cmd << ": " << e.what() << "\n";
    return 2;
  } catch (const io_error& e) {
    err << "diskcert " << cmd << ": " << e.what() << "\n";
    return 6;
  } catch (const std::filesystem::filesystem_error& e) {
    err << "diskcert " << cmd << ": " << e.what() << "\n";
    return 6;
  } catch (const std::length_error& e) {  // a work limit (the quadrature's panels): nothing decided, nothing wrong
    err << "diskcert " << cmd << ": undecided, outside this release: " << e.what() << "\n";
    return 5;
  } catch (const std::exception& e) {
    err << "diskcert " << cmd << ": verification failed: " << e.what() << "\n";
    return 4;
  }
}

}  // namespace diskcert
