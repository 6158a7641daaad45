#include "report/report_index.hpp"

#include <mpfr.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "diskcert_version.hpp"
#include "report/svg_plot.hpp"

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
    fs::copy_file(p, dir / "data" / p.filename(), fs::copy_options::overwrite_existing);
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

  std::ostringstream md, html;
  const std::string software = std::string("diskcert ") + DISKCERT_VERSION + " (" + DISKCERT_GIT_COMMIT + "), g++ " + __VERSION__ + ", MPFR " + mpfr_get_version();
  md << "# diskcert report\n\nEverything below was computed by " << software
     << ". Each enclosure in the linked files is rigorous unless it is labelled an estimate.\n\n";
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>diskcert report</title>\n"
       << "<style>body{font-family:sans-serif;max-width:1150px;margin:2em auto;padding:0 1em}table{border-collapse:collapse}"
       << "td,th{border:1px solid #bbb;padding:4px 8px;vertical-align:top}.certified{color:#176d2c}.refuted{color:#b3261e}.undecided{color:#8a6d00}</style>"
       << "</head><body>\n<h1>diskcert report</h1>\n<p>Everything below was computed by " << xml_escape(software)
       << ". Each enclosure in the linked files is rigorous unless it is labelled an estimate.</p>\n";
  md << "## Certificates of the published claims\n\n";
  html << "<h2>Certificates of the published claims</h2>\n";
  if (claims.empty()) {
    md << "(none in this directory: run `diskcert prove proofs --out " << dir_text << "`)\n\n";
    html << "<p>(none in this directory)</p>\n";
  } else {
    md << "| claim | statement | verdict | why | certificate |\n|---|---|---|---|---|\n";
    html << "<table><tr><th>claim</th><th>statement</th><th>verdict</th><th>why</th><th>certificate</th></tr>\n";
    for (const auto& c : claims) {
      md << "| [" << c.claim << "](" << c.claim << ".md) | " << md_cell(c.statement) << " | **" << c.verdict << "** | " << md_cell(c.reason) << " | [JSON](" << c.claim
         << ".json) |\n";
      html << "<tr><td><a href=\"" << xml_escape(c.claim) << ".md\">" << xml_escape(c.claim) << "</a></td><td>" << xml_escape(c.statement) << "</td><td class=\""
           << xml_escape(c.verdict) << "\"><b>" << xml_escape(c.verdict) << "</b></td><td>" << xml_escape(c.reason) << "</td><td><a href=\"" << xml_escape(c.claim)
           << ".json\">JSON</a></td></tr>\n";
    }
    html << "</table>\n";
    md << "\n";
  }
  const auto section = [&](const char* title, const std::vector<link>& links, const char* missing) {
    md << "## " << title << "\n\n";
    html << "<h2>" << title << "</h2>\n";
    if (links.empty()) {
      md << missing << "\n\n";
      html << "<p>" << xml_escape(missing) << "</p>\n";
      return;
    }
    for (const auto& l : links) {
      if (l.image) md << "![" << l.title << "](" << l.target << ")\n\n";
      md << "- [" << l.title << "](" << l.target << ") (" << l.what << ")\n";
      if (l.image) html << "<p><img src=\"" << xml_escape(l.target) << "\" alt=\"" << xml_escape(l.title) << "\" style=\"max-width:100%\"></p>\n";
      html << "<p><a href=\"" << xml_escape(l.target) << "\">" << xml_escape(l.title) << "</a> (" << l.what << ")</p>\n";
    }
    md << "\n";
  };
  section("Diagram", diagram, "(not in this directory: run `diskcert diagram --out DIR`)");
  section("Curve tables", tables, "(none found in data/)");
  section("Error against time, extreme cases", figures, "(none found in data/benchmarks/)");
  html << "</body></html>\n";
  write_file_atomically((dir / "index.md").string(), md.str());
  write_file_atomically((dir / "index.html").string(), html.str());
}

}  // namespace diskcert
