#include "report/report_index.hpp"

#include <mpfr.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "diskcert_version.hpp"
#include "report/markdown_html.hpp"
#include "records/provenance.hpp"
#include "report/report_summary.hpp"
#include "report/svg_plot.hpp"
#include "util/input.hpp"
#include "util/output.hpp"

namespace fs = std::filesystem;

namespace diskcert {

namespace {
std::string clean(std::string s) {
  std::replace(s.begin(), s.end(), '\t', ' ');
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

std::vector<claim_row> read_claims(const fs::path& p) {
  std::vector<claim_row> rows;
  std::ifstream f(p);
  for (std::string line; std::getline(f, line);) {
    std::vector<std::string> cols;
    std::istringstream is(line);
    for (std::string c; std::getline(is, c, '\t');) cols.push_back(c);
    if (cols.size() == 4) rows.push_back({cols[0], cols[1], cols[2], cols[3]});
  }
  return rows;
}

struct link {
  std::string title, target, what;
  bool image = false;
};
}  // namespace

std::string md_cell(const std::string& text) {
  std::string r;
  for (char c : text) {
    if (c == '|') r += "\\|";
    else r += (c == '\n' ? ' ' : c);
  }
  return r;
}

std::string claims_tsv(const std::vector<claim_row>& rows) {
  std::string s;
  for (const auto& r : rows) s += clean(r.claim) + "\t" + clean(r.verdict) + "\t" + clean(r.statement) + "\t" + clean(r.reason) + "\n";
  return s;
}

void write_report_index(const std::string& dir_text) {
  const fs::path dir = fs::absolute(dir_text);
  const fs::path data = fs::path(DISKCERT_SOURCE_DIR) / "data";
  // the report stands on its own: the tables and figures it links are copied into DIR/data/
  const auto rel = [&](const fs::path& p) {
    fs::create_directories(dir / "data");
    write_output_file((dir / "data" / p.filename()).string(), read_text_file(p.string()));
    return "data/" + p.filename().generic_string();
  };
  const std::vector<claim_row> claims = read_claims(dir / "claims.tsv");
  std::vector<link> diagram, tables, figures;
  if (fs::exists(dir / "diagram.svg")) {
    diagram.push_back({"Fig. 3 redrawn from certified box chains", "diagram.svg", "SVG", true});
    if (fs::exists(dir / "diagram.png")) diagram.push_back({"the same as PNG", "diagram.png", "PNG"});
    diagram.push_back({"what each curve guarantees, sections and crossings", "diagram.md", "Markdown"});
    diagram.push_back({"every box of every curve (ends rounded outward)", "diagram_boxes.csv", "CSV"});
  }
  for (int l = 1; l <= 64; ++l) {
    const fs::path t = data / ("curve_region_" + std::to_string(l) + ".csv");
    if (fs::exists(t)) tables.push_back({"resonance curve of region " + std::to_string(l) + ": enclosures of a, |A|, lambda, delta, rho", rel(t), "CSV"});
  }
  if (fs::exists(data / "benchmarks" / "error_vs_time.svg")) {
    figures.push_back({"error against run time (precision ladder)", rel(data / "benchmarks" / "error_vs_time.svg"), "SVG", true});
    figures.push_back({"the same figures as a table", rel(data / "benchmarks" / "error_vs_time.csv"), "CSV"});
  }
  if (fs::exists(data / "benchmarks" / "extremes.md")) figures.push_back({"extreme and stiff parameters", rel(data / "benchmarks" / "extremes.md"), "Markdown"});

  std::ostringstream md;
  const std::string software = std::string("diskcert ") + DISKCERT_VERSION + " (" + DISKCERT_GIT_COMMIT + "), g++ " + __VERSION__ + ", MPFR " + mpfr_get_version();
  md << "# diskcert report\n\nCertificates for the claims of the paper *" << paper_title
     << "*: its instability sections and their ends (Section 6, the test (6.9) on the resonance curves (5.3)), the stability elsewhere "
        "(Section 6, the last sentence, the test (6.8)), the Hamiltonian (4.4)-(4.7) and the series (3.4), and its Fig. 3.\n\n"
     << "Everything below was computed by " << software
     << ". Each enclosure in the linked files is rigorous unless it is labelled an estimate; every certificate can be rechecked "
        "from its file alone with `diskcert check`.\n\n";
  std::vector<std::string> names;
  for (const auto& c : claims) names.push_back(c.claim);
  md << summary_markdown(read_summary(dir.string(), names));
  md << "## Certificates of the published claims\n\n";
  if (claims.empty()) {
    md << "(none in this directory: run `diskcert prove proofs --out " << dir_text << "`)\n\n";
  } else {
    md << "| claim | statement | verdict | why | certificate |\n|---|---|---|---|---|\n";
    for (const auto& c : claims)
      md << "| [" << c.claim << "](" << c.claim << ".md) | " << md_cell(c.statement) << " | **" << c.verdict << "** | " << md_cell(c.reason) << " | [JSON](" << c.claim
         << ".json) |\n";
    md << "\n";
  }
  const auto section = [&](const char* title, const std::vector<link>& links, const char* missing) {
    md << "## " << title << "\n\n";
    if (links.empty()) {
      md << missing << "\n\n";
      return;
    }
    for (const auto& l : links) {
      if (l.image) md << "![" << l.title << "](" << l.target << ")\n\n";
      md << "- [" << l.title << "](" << l.target << ") (" << l.what << ")\n";
    }
    md << "\n";
  };
  section("Diagram", diagram, "(not in this directory: run `diskcert diagram --out DIR`)");
  section("Curve tables", tables, "(none found in data/)");
  section("Error against time, extreme cases", figures, "(none found in data/benchmarks/)");
  write_output_file((dir / "index.md").string(), md.str());
  // every Markdown page of the report also as HTML (links between pages point at the HTML)
  for (const fs::path& d : {dir, dir / "data"}) {
    if (!fs::is_directory(d)) continue;
    for (const auto& e : fs::directory_iterator(d)) {
      if (e.path().extension() != ".md") continue;
      const std::string page = read_text_file(e.path().string());
      const size_t h = page.find("# ");
      std::string title = h == 0 ? page.substr(2, page.find('\n') - 2) : e.path().stem().string();
      title.erase(std::remove(title.begin(), title.end(), '`'), title.end());
      fs::path html = e.path();
      html.replace_extension(".html");
      write_output_file(html.string(), markdown_html(page, title));
    }
  }
}

}  // namespace diskcert
