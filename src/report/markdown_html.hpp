#pragma once
// The Markdown diskcert writes, as a standalone HTML page (UTF-8, no scripts, no external files), so
// that a report folder reads the same in any browser, served or opened from disk.
//
// markdown_html(md, title) understands exactly the subset the report writers use: ATX headings,
// paragraphs, "- " lists, "> " quote boxes (with lists inside), pipe tables (header, separator,
// rows; "\|" for a literal bar), fenced code blocks, and inline `code`, **bold**, [text](link) and
// ![alt](image).  Relative links to X.md become X.html (every Markdown page of a report gets its HTML
// page).  Anything else is shown as text: all text is escaped, nothing is interpreted as HTML.
#include <string>

namespace diskcert {

std::string markdown_html(const std::string& md, const std::string& title);

}  // namespace diskcert
