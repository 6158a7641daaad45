#pragma once
// The report index: one page (index.md and index.html) in a report directory that links every
// certificate, the diagram, the curve tables and the benchmark figures.
//
// write_report_index(dir) reads what is there -- claims.tsv (written by `diskcert prove`: claim,
// verdict, statement, reason), diagram.svg / .md / _boxes.csv / .png (written by `diskcert
// diagram`) -- and links the tables and figures kept in the source tree's data/ directory
// (relative links when dir lies inside the tree).  Both commands call it last, so the index always
// lists what the directory holds.  The index opens with the summary of report_summary.hpp; every
// Markdown page of the folder (and of its data/) is also written as HTML (markdown_html.hpp), so
// the folder reads the same in a browser.  Files are written atomically.
#include <string>
#include <vector>

namespace diskcert {

struct claim_row {
  std::string claim, verdict, statement, reason;
};

// Text for a Markdown table cell: '|' escaped, newlines as spaces.
std::string md_cell(const std::string& text);

// claims.tsv: one claim per line, tab-separated, tabs and newlines in fields replaced by spaces.
std::string claims_tsv(const std::vector<claim_row>& rows);

void write_report_index(const std::string& dir);

}  // namespace diskcert
