// The box chains of Fig. 3, the centred form of delta in a, the diagram files, the
// report index and `diskcert physical`.
#define BOOST_TEST_MODULE diagram
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "diagram/diagram.hpp"
#include "diagram/trace.hpp"
#include "report/svg_plot.hpp"
#include "interval/decimal.hpp"
#include "model/delta_slope.hpp"
#include "model/evaluate.hpp"
#include "reference_model.hpp"
#include "test_support.hpp"

using namespace diskcert;
namespace fs = std::filesystem;
using testing_support::run;

namespace {
std::string dec(double x) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}
// A random double in [lo, hi] (callers print it with 17 digits and check the decimal is still inside).
double inside(std::mt19937_64& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
std::string slurp(const fs::path& p) { return testing_support::file_text(p.string()); }
}  // namespace

// Border and resonance boxes contain the curve at random a of their cells (60-digit reference).
BOOST_AUTO_TEST_CASE(explicit_chains_contain_their_curves) {
  std::mt19937_64 rng(testing_support::test_seed() + 10);
  for (int l = 1; l <= 4; ++l) {
    for (const traced_curve& c : {trace_border(l, 2.5), trace_resonance(l, 2.5)}) {
      BOOST_TEST_REQUIRE(c.boxes.size() > 50u);
      for (size_t i = 1; i < c.boxes.size(); ++i) BOOST_TEST(c.boxes[i].a_lo == c.boxes[i - 1].a_hi);  // contiguous
      for (int k = 0; k < 40; ++k) {
        const auto& b = c.boxes[std::uniform_int_distribution<size_t>(0, c.boxes.size() - 1)(rng)];
        const reference::real a(dec(inside(rng, b.a_lo, b.a_hi)));
        if (!(a >= b.a_lo && a <= b.a_hi)) continue;  // the decimal fell outside the cell
        using std::tan; using std::cos; using std::sin;
        const reference::real f = c.kind == "resonance" ? -cos(2 * a) / (sin(2 * a) * a) : (l % 2 ? tan(a) / a : -cos(a) / (sin(a) * a));
        BOOST_TEST((f >= b.b_lo && f <= b.b_hi), c.kind << " region " << l << " a = " << a.str(20) << " f = " << f.str(20) << " box [" << b.b_lo << ", " << b.b_hi << "]");
      }
    }
  }
}

// The centred form contains delta at random points of the a-box (independent reference) and is tighter than the naive form.
BOOST_AUTO_TEST_CASE(centred_form_of_delta_contains_reference) {
  std::mt19937_64 rng(testing_support::test_seed() + 11);
  int tighter = 0;
  for (int k = 0; k < 12; ++k) {
    const int l = 1 + k % 3;
    const double lo = (l - 1) * M_PI / 2 + 0.3 + 0.5 * std::uniform_real_distribution<double>(0, 1)(rng), w = 0.004;
    const double bmax = l % 2 ? std::tan(lo + w) / (lo + w) : -1 / (std::tan(lo + w) * (lo + w));
    const double b = std::uniform_real_distribution<double>(0.2, 0.8)(rng) * std::min(bmax, 2.0);
    const idouble box(lo, lo + w), bb(b);
    const idouble centred = delta_on_a_box(box, bb);
    const idouble naive = delta_and_a_derivative(box, bb).delta;
    if (centred.upper() - centred.lower() < 0.5 * (naive.upper() - naive.lower())) ++tighter;
    for (int j = 0; j < 3; ++j) {
      const std::string as = dec(inside(rng, lo, lo + w));
      const reference::values r = reference::at_point(as, dec(b), l);
      testing_support::mp ref(256);
      mpfr_set_str(ref.v, r.delta.str(50).c_str(), 10, MPFR_RNDN);
      BOOST_TEST(testing_support::contains(centred, ref.v, 1e-25), "a = " << as << " b = " << b);
    }
  }
  BOOST_TEST(tighter >= 10);
}

// The mean value form in both a and b contains delta at random points of the (a, b) box (independent
// reference) and is far tighter than either naive enclosure.
BOOST_AUTO_TEST_CASE(two_parameter_form_of_delta_contains_reference) {
  std::mt19937_64 rng(testing_support::test_seed() + 13);
  int tighter = 0;
  for (int k = 0; k < 9; ++k) {
    const int l = 1 + k % 3;
    const double lo = (l - 1) * M_PI / 2 + 0.4 + 0.5 * std::uniform_real_distribution<double>(0, 1)(rng), w = 0.005;
    const double bmax = l % 2 ? std::tan(lo + w) / (lo + w) : -1 / (std::tan(lo + w) * (lo + w));
    const double blo = std::uniform_real_distribution<double>(0.2, 0.7)(rng) * std::min(bmax, 2.0), bw = 0.01 * blo;
    const idouble box(lo, lo + w), bb(blo, blo + bw);
    const idouble both = delta_on_box(box, bb).value;
    const idouble naive = delta_and_derivative(box, bb, parameter::b).delta;
    if (both.upper() - both.lower() < 0.2 * (naive.upper() - naive.lower())) ++tighter;
    for (int j = 0; j < 3; ++j) {
      const std::string as = dec(inside(rng, lo, lo + w)), bs = dec(inside(rng, blo, blo + bw));
      const reference::values r = reference::at_point(as, bs, l);
      testing_support::mp ref(256);
      mpfr_set_str(ref.v, r.delta.str(50).c_str(), 10, MPFR_RNDN);
      BOOST_TEST(testing_support::contains(both, ref.v, 1e-25), "a = " << as << " b = " << bs);
    }
  }
  BOOST_TEST(tighter >= 7);
}

// kappa^4 delta (delta_form::kappa4, what the plane encloses) against kappa^4 delta of the 60-digit
// reference, at random points next to |A| = 1 where delta grows like 1/sin^2 2 pi lambda, by the
// direct run, the second-order box form and the second-order edge form; and there the scaled form is
// relatively tighter than delta's own (what makes the boundary boxes of S large).
BOOST_AUTO_TEST_CASE(kappa4_form_of_delta_contains_reference) {
  std::mt19937_64 rng(testing_support::test_seed() + 17);
  int tighter = 0, n = 0;
  for (int k = 0; k < 9; ++k) {
    const int l = 1 + k % 3;
    const double a = (l - 1) * M_PI / 2 + 0.5 + 0.5 * std::uniform_real_distribution<double>(0, 1)(rng);
    const double A_target = (l % 2 ? 1 : -1) * (0.99 + 0.009 * std::uniform_real_distribution<double>(0, 1)(rng));
    const double b = (A_target - std::cos(2 * a)) / (a * std::sin(2 * a));
    const std::string as = dec(a), bs = dec(b);
    const reference::values r = reference::at_point(as, bs, l);
    testing_support::mp ref(256), k2(256);
    mpfr_set_str(ref.v, r.delta.str(50).c_str(), 10, MPFR_RNDN);
    mpfr_set_str(k2.v, r.kappa.str(50).c_str(), 10, MPFR_RNDN);
    mpfr_pow_ui(k2.v, k2.v, 4, MPFR_RNDN);
    mpfr_mul(ref.v, ref.v, k2.v, MPFR_RNDN);  // kappa^4 delta, 250 bits
    const idouble ai = parse_interval<idouble>(as), bi = parse_interval<idouble>(bs);
    const idouble direct = detail::delta_for(ai, bi, l, 0, delta_form::kappa4);
    BOOST_TEST(testing_support::contains(direct, ref.v, 1e-25), "a = " << as << " b = " << bs);
    const idouble abox(ai.lower(), ai.upper() + 1e-4), bbox(bi.lower(), bi.upper() + 1e-4 * b);
    const idouble on_box = delta_on_box_second_order(abox, bbox, 24, delta_form::kappa4).value;
    const idouble on_edge = delta_on_a_edge_second_order(abox, bi, 24, delta_form::kappa4);
    BOOST_TEST(testing_support::contains(on_box, ref.v, 1e-25), "box at a = " << as << " b = " << bs);
    BOOST_TEST(testing_support::contains(on_edge, ref.v, 1e-25), "edge at a = " << as << " b = " << bs);
    const idouble plain = delta_on_box_second_order(abox, bbox, 24).value;
    const auto rel = [](const idouble& x) { return (x.upper() - x.lower()) / std::min(std::abs(x.lower()), std::abs(x.upper())); };
    ++n;
    if (rel(on_box) < 0.5 * rel(plain)) ++tighter;
  }
  BOOST_TEST(tighter == n);
}

// The delta = 0 chain: delta changes sign across random boxes (MPFR, at random edge points), no gaps.
BOOST_AUTO_TEST_CASE(delta_zero_chain_changes_sign_across_each_box) {
  std::mt19937_64 rng(testing_support::test_seed() + 12);
  const traced_curve c = trace_delta_zero(2, 2.5, {}, 24);
  BOOST_TEST_REQUIRE(c.boxes.size() > 10u);
  BOOST_TEST(c.gaps == 0);
  for (size_t i = 1; i < c.boxes.size(); ++i) BOOST_TEST(c.boxes[i].a_lo == c.boxes[i - 1].a_hi);
  precision_guard g(128);
  for (int k = 0; k < 8; ++k) {
    const auto& b = c.boxes[std::uniform_int_distribution<size_t>(0, c.boxes.size() - 1)(rng)];
    const imp a(inside(rng, b.a_lo, b.a_hi));
    const auto lo = evaluate_point<imp>(a, imp(b.b_lo), q_delta), hi = evaluate_point<imp>(a, imp(b.b_hi), q_delta);
    BOOST_TEST((lo.delta->upper() < 0));
    BOOST_TEST((hi.delta->lower() > 0));
  }
}

// One colour per meaning, told apart also in grey scale: the luminances of any two differ by >= 0.1.
BOOST_AUTO_TEST_CASE(the_palette_is_told_apart_in_grey_scale) {
  const auto luminance = [](const std::string& hex) {
    const auto channel = [&](int i) { return std::stoi(hex.substr(1 + 2 * i, 2), nullptr, 16) / 255.0; };
    return 0.2126 * channel(0) + 0.7152 * channel(1) + 0.0722 * channel(2);
  };
  const std::vector<std::string> colours = {palette::stable, palette::delta_zero, palette::resonance, palette::section, palette::border, palette::excluded};
  for (size_t i = 0; i < colours.size(); ++i)
    for (size_t j = i + 1; j < colours.size(); ++j)
      BOOST_TEST(std::abs(luminance(colours[i]) - luminance(colours[j])) >= 0.1, colours[i] << " vs " << colours[j]);
}

BOOST_AUTO_TEST_CASE(diagram_files_and_report_index) {
  const fs::path d = fs::temp_directory_path() / ("diskcert-diagram-" + std::to_string(::getpid()));
  fs::remove_all(d);
  const auto r = run({"diagram", "--regions", "2", "--cells", "16", "--out", d.string(), "--threads", "2"});
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  for (const char* f : {"diagram.svg", "diagram_boxes.csv", "diagram.md", "index.md", "index.html"}) BOOST_TEST(fs::exists(d / f), f);
  const std::string svg = slurp(d / "diagram.svg"), csv = slurp(d / "diagram_boxes.csv"), md = slurp(d / "index.md"), html = slurp(d / "index.html");
  BOOST_TEST(svg.find("<svg") == 0u);
  BOOST_TEST(svg.find("hatch0") != std::string::npos);
  // the boxes of a kind are one path each, not a rectangle per box; in the palette's colours
  BOOST_TEST(svg.find("fill-opacity=\"0.35\" stroke=\"none\"/>") == std::string::npos);
  for (const char* c : {palette::resonance, palette::delta_zero}) BOOST_TEST(svg.find(std::string("<path fill=\"") + c) != std::string::npos, c);
  BOOST_TEST(svg.find(std::string("stroke=\"") + palette::section) != std::string::npos);
  for (const char* kind : {"\nborder,1,", "\nresonance,2,", "\ndelta_zero,1,", "\ndelta_zero,2,", "\nsection_end,1,", "\ncrossing,2,"})
    BOOST_TEST(csv.find(kind) != std::string::npos, kind);
  // every CSV line has 6 fields and lo <= hi
  std::istringstream lines(csv);
  int rows = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#' || line.rfind("kind", 0) == 0) continue;
    std::vector<std::string> f;
    std::istringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    BOOST_TEST_REQUIRE(f.size() == 6u, line);
    BOOST_TEST(std::stod(f[2]) <= std::stod(f[3]), line);
    BOOST_TEST(std::stod(f[4]) <= std::stod(f[5]), line);
    ++rows;
  }
  BOOST_TEST(rows > 100);
  // every relative link of the index resolves
  const std::regex link("\\]\\(([^)]+)\\)");
  int links = 0;
  for (auto it = std::sregex_iterator(md.begin(), md.end(), link); it != std::sregex_iterator(); ++it) {
    const std::string target = (*it)[1].str();
    BOOST_TEST(fs::exists(d / target), "index.md links " << target);
    ++links;
  }
  BOOST_TEST(links >= 5);
  BOOST_TEST(html.find("diagram.svg") != std::string::npos);
  // bad input: nothing written
  const fs::path e = d / "bad";
  for (const auto& args : std::vector<std::vector<std::string>>{{"diagram", "--regions", "0", "--out", e.string()},
                                                               {"diagram", "--b-max", "nan", "--out", e.string()},
                                                               {"diagram", "--b-max", "0.01", "--out", e.string()},
                                                               {"diagram", "--cells", "2", "--out", e.string()}}) {
    const auto b = run(args);
    BOOST_TEST(b.code == 2);
    BOOST_TEST(!fs::exists(e));
  }
  fs::remove_all(d);
}

// diagram --plane DIR: the stable boxes of the plane certificates in DIR shaded and listed (and none
// without --plane); a --plane that is not a directory is refused with nothing written.
BOOST_AUTO_TEST_CASE(diagram_shades_the_certified_stable_area_of_plane_certificates) {
  const fs::path d = fs::temp_directory_path() / ("diskcert-diagram-plane-" + std::to_string(::getpid()));
  fs::remove_all(d);
  const auto p = run({"plane", "--region", "2", "--b-min", "0.05", "--b-max", "0.06", "--out", d.string(), "--threads", "2"});
  BOOST_TEST_REQUIRE(p.code == 0, p.err);
  const auto r = run({"diagram", "--regions", "2", "--cells", "16", "--out", d.string(), "--threads", "2", "--plane", d.string()});
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  const std::string md = slurp(d / "diagram.md"), svg = slurp(d / "diagram.svg");
  BOOST_TEST(md.find("The certified-stable area") != std::string::npos);
  BOOST_TEST(md.find("`plane_region2.json`") != std::string::npos);
  BOOST_TEST(svg.find("certified stable, delta != 0") != std::string::npos);
  BOOST_TEST(r.out.find("region 2: certified-stable area shaded from plane_region2.json") != std::string::npos, r.out);
  BOOST_TEST(r.out.find("boxes, certified)") != std::string::npos, r.out);
  BOOST_TEST(r.out.find(" (0 boxes") == std::string::npos, r.out);
  const fs::path e = d / "unshaded";
  const auto u = run({"diagram", "--regions", "1", "--cells", "16", "--out", e.string(), "--threads", "2"});
  BOOST_TEST_REQUIRE(u.code == 0, u.err);
  BOOST_TEST(slurp(e / "diagram.md").find("The certified-stable area") == std::string::npos);
  const fs::path bad = d / "bad";
  BOOST_TEST(run({"diagram", "--out", bad.string(), "--plane", (d / "missing").string()}).code == 2);
  BOOST_TEST(!fs::exists(bad));
  fs::remove_all(d);
}

BOOST_AUTO_TEST_CASE(physical_parameters_map_by_4_8) {
  // vertical: a = W (2h/g)^(1/2), b = 4g/(W^2 R); horizontal: W -> 2W.  R = 0.08, W = 30, h = 0.04, g = 9.81.
  const auto v = run({"physical", "--radius", "0.08", "--spin", "30", "--axis", "vertical", "--height", "0.04", "--g", "9.81", "--format", "json"});
  BOOST_TEST_REQUIRE(v.code == 0, v.err);
  const auto h = run({"physical", "--radius", "0.08", "--spin", "15", "--axis", "horizontal", "--height", "0.04", "--g", "9.81", "--format", "json"});
  BOOST_TEST_REQUIRE(h.code == 0, h.err);
  const std::regex re("\"b\": \\{\\s*\"lo\": \"([^\"]+)\",\\s*\"hi\": \"([^\"]+)\"");
  for (const std::string* out : {&v.out, &h.out}) {
    std::smatch m;
    BOOST_TEST_REQUIRE(std::regex_search(*out, m, re));
    const reference::real b = reference::real(4) * reference::real("9.81") / (reference::real(900) * reference::real("0.08"));
    BOOST_TEST((reference::real(m[1].str()) <= b && b <= reference::real(m[2].str())), m[1].str() << " " << m[2].str());
  }
  // the same (a, b) for both axes (2 * 15 = 30), so the same verdict
  const std::regex verdict("\"verdict\": \"([a-z_]+)\"");
  std::smatch mv, mh;
  BOOST_TEST_REQUIRE(std::regex_search(v.out, mv, verdict));
  BOOST_TEST_REQUIRE(std::regex_search(h.out, mh, verdict));
  BOOST_TEST(mv[1].str() == mh[1].str());
  // the nearest flagged points are a search's findings, which check cannot derive: in the text only
  BOOST_TEST(v.out.find("nearest_flagged") == std::string::npos);
  const auto t = run({"physical", "--radius", "0.08", "--spin", "30", "--axis", "vertical", "--height", "0.04", "--g", "9.81"});
  BOOST_TEST(t.out.find("resonance curve") != std::string::npos, t.out);
  for (const auto& args : std::vector<std::vector<std::string>>{{"physical", "--radius", "0.1", "--spin", "10", "--height", "0.05"},
                                                               {"physical", "--radius", "-0.1", "--spin", "10", "--axis", "vertical", "--height", "0.05"},
                                                               {"physical", "--radius", "0.1", "--spin", "nan", "--axis", "vertical", "--height", "0.05"},
                                                               {"physical", "--radius", "0.1", "--spin", "10", "--axis", "diagonal", "--height", "0.05"},
                                                               {"physical", "--radius", "0.1", "--spin", "10", "--axis", "vertical", "--height", "0"},
                                                               {"physical", "--radius", "0.1", "--spin", "10", "--axis", "vertical", "--height", "0.05", "--g", "0"}}) {
    const auto b = run(args);
    BOOST_TEST(b.code == 2);
    BOOST_TEST(b.out.empty());
    BOOST_TEST(!b.err.empty());
  }
}

// What the frame clips away is not written, and everything that meets the frame is: a box inside, one
// straddling the frame and one outside give two rectangles; a polygon half outside is cut at the frame;
// a line that leaves and re-enters the frame is two polylines.
BOOST_AUTO_TEST_CASE(the_plot_writes_only_what_its_frame_shows) {
  svg_axes ax;
  ax.id = "t";
  ax.x_lo = 0, ax.x_hi = 1, ax.y_lo = 0, ax.y_hi = 1;
  svg_boxes bx;
  bx.boxes = {{0.2, 0.3, 0.2, 0.3}, {0.9, 1.2, 0.5, 0.6}, {5, 6, 5, 6}};
  svg_polygon poly;
  poly.points = {{0.5, 0.5}, {3, 0.5}, {3, 0.8}, {0.5, 0.8}};
  svg_series line;
  line.markers = false;
  line.points = {{0.1, 0.1}, {0.2, 0.2}, {5, 5}, {6, 6}, {0.3, 0.3}, {0.4, 0.4}};
  const std::string svg = render_plot(ax, {poly}, {bx}, {line}, {});
  const auto count = [&](const std::string& what) {
    size_t n = 0;
    for (size_t at = svg.find(what); at != std::string::npos; at = svg.find(what, at + 1)) ++n;
    return n;
  };
  const size_t path = svg.find("<path fill=");
  BOOST_REQUIRE(path != std::string::npos);
  const std::string d = svg.substr(path, svg.find("/>", path) - path);
  BOOST_TEST(std::count(d.begin(), d.end(), 'z') == 2);  // two rectangles in the box path
  BOOST_TEST(count("<polyline") == 2u);
  BOOST_TEST(count("<polygon") == 1u);
  // the polygon's vertices lie within a pixel of the frame (x from 80 to 80 + 510 by default)
  const size_t p = svg.find("<polygon");
  const std::string pts = svg.substr(svg.find("points=\"", p) + 8, svg.find('"', svg.find("points=\"", p) + 8) - svg.find("points=\"", p) - 8);
  std::istringstream in(pts);
  double x, y;
  char comma;
  while (in >> x >> comma >> y) BOOST_TEST(x <= 80 + 510 + 1 + 1e-9);
}


// A delta = 0 box is accepted only where delta's sign on both edges is certain: a box of the traced
// chain holds; lowered (or raised) so that its bottom (or top) edge meets delta = 0, where the
// enclosure over the thick edge contains 0, it is refused.  The edge found by bisection on the
// certified signs over the edge [a_lo, a_hi] x {b}.
BOOST_AUTO_TEST_CASE(delta_zero_box_refused_where_an_edge_sign_is_uncertain) {
  const traced_curve c = trace_delta_zero(1, 2.5, {}, 12);
  BOOST_TEST_REQUIRE(c.boxes.size() > 4u);
  const curve_box& x = c.boxes[c.boxes.size() / 2];
  BOOST_TEST_REQUIRE(chain_box_holds(chain_kind::delta_zero, 1, x));
  const auto edge = [&](double b) { return delta_on_a_box(idouble(x.a_lo, x.a_hi), idouble(b)); };
  double lo = x.b_lo, hi = x.b_hi, straddle = NAN;
  for (int it = 0; it < 200 && std::isnan(straddle); ++it) {
    const double m = lo + (hi - lo) / 2;
    const idouble d = edge(m);
    if (d.upper() < 0) lo = m;
    else if (d.lower() > 0) hi = m;
    else straddle = m;
  }
  BOOST_TEST_REQUIRE(!std::isnan(straddle));
  const idouble d = edge(straddle);
  BOOST_TEST_REQUIRE((d.lower() < 0 && d.upper() > 0));
  BOOST_TEST(!chain_box_holds(chain_kind::delta_zero, 1, curve_box{x.a_lo, x.a_hi, straddle, x.b_hi}));  // bottom edge straddles
  BOOST_TEST(!chain_box_holds(chain_kind::delta_zero, 1, curve_box{x.a_lo, x.a_hi, x.b_lo, straddle}));  // top edge straddles
  BOOST_TEST(!chain_box_holds(chain_kind::delta_zero, 1, curve_box{x.a_lo, x.a_hi, x.b_hi, x.b_hi + (x.b_hi - x.b_lo)}));  // both edges positive
}

// The chains of the explicit curves reach the frame: the cell where the curve crosses b = b_max may
// reach into the frame and is kept; tracing stops only at a cell certainly above it.  So the last box
// reaches b_max (or the chain ends at the end of the tracer's a-range), and the boxes are contiguous.
BOOST_AUTO_TEST_CASE(explicit_chains_reach_the_frame) {
  for (int l = 1; l <= 3; ++l) {
    for (const double b_max : {1.5, 2.5}) {
      for (const traced_curve& c : {trace_border(l, b_max), trace_resonance(l, b_max)}) {
        BOOST_TEST_REQUIRE(!c.boxes.empty());
        const curve_box& last = c.boxes.back();
        BOOST_TEST(last.b_lo <= b_max, c.kind << " region " << l);
        BOOST_TEST(last.b_hi >= b_max, c.kind << " region " << l << ": the chain stops at b = " << last.b_hi << " below the frame " << b_max);
      }
    }
  }
}
