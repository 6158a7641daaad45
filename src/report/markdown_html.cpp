#include "report/markdown_html.hpp"

#include <sstream>
#include <vector>

#include "report/svg_plot.hpp"

namespace diskcert {

namespace {

bool starts(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

std::string link_target(std::string t) {
  const bool relative = t.find("://") == std::string::npos && !starts(t, "/") && !starts(t, "#");
  if (relative && t.size() > 3 && t.compare(t.size() - 3, 3, ".md") == 0) t = t.substr(0, t.size() - 3) + ".html";
  return t;
}

// Inline markup of one line: `code`, **bold**, ![alt](src), [text](href); everything else escaped.
std::string inline_html(const std::string& s) {
  std::string out;
  size_t i = 0;
  while (i < s.size()) {
    if (s[i] == '`') {
      const size_t e = s.find('`', i + 1);
      if (e != std::string::npos) { out += "<code>" + xml_escape(s.substr(i + 1, e - i - 1)) + "</code>"; i = e + 1; continue; }
    }
    if (starts(s.substr(i, 2), "**")) {
      const size_t e = s.find("**", i + 2);
      if (e != std::string::npos) { out += "<b>" + inline_html(s.substr(i + 2, e - i - 2)) + "</b>"; i = e + 2; continue; }
    }
    const bool image = s[i] == '!' && i + 1 < s.size() && s[i + 1] == '[';
    if (s[i] == '[' || image) {
      const size_t open = i + (image ? 1 : 0), close = s.find("](", open);
      const size_t end = close == std::string::npos ? close : s.find(')', close + 2);
      if (end != std::string::npos) {
        const std::string text = s.substr(open + 1, close - open - 1), target = link_target(s.substr(close + 2, end - close - 2));
        out += image ? "<img src=\"" + xml_escape(target) + "\" alt=\"" + xml_escape(text) + "\" style=\"max-width:100%\">"
                     : "<a href=\"" + xml_escape(target) + "\">" + inline_html(text) + "</a>";
        i = end + 1;
        continue;
      }
    }
    if (s[i] == '\\' && i + 1 < s.size() && s[i + 1] == '|') { out += "|"; i += 2; continue; }
    out += xml_escape(std::string(1, s[i]));
    ++i;
  }
  return out;
}

std::vector<std::string> table_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cur;
  for (size_t i = 1; i < line.size(); ++i) {  // past the leading '|'
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') { cur += "\\|"; ++i; continue; }
    if (line[i] == '|') { cells.push_back(cur); cur.clear(); continue; }
    cur += line[i];
  }
  for (auto& c : cells) {
    const size_t a = c.find_first_not_of(' '), b = c.find_last_not_of(' ');
    c = a == std::string::npos ? "" : c.substr(a, b - a + 1);
  }
  return cells;
}

// The HTML of a block of lines that are not code, tables or quotes: headings, lists, paragraphs.
struct block_writer {
  std::ostringstream& o;
  bool in_list = false, in_para = false;
  void close() {
    if (in_list) o << "</ul>\n";
    if (in_para) o << "</p>\n";
    in_list = in_para = false;
  }
  void line(const std::string& l) {
    if (l.empty()) { close(); return; }
    if (starts(l, "#")) {
      close();
      const size_t n = std::min<size_t>(l.find_first_not_of('#'), 6);
      o << "<h" << n << ">" << inline_html(l.substr(l.find_first_not_of(' ', n))) << "</h" << n << ">\n";
      return;
    }
    if (starts(l, "- ")) {
      if (in_para) { o << "</p>\n"; in_para = false; }
      if (!in_list) { o << "<ul>\n"; in_list = true; }
      o << "<li>" << inline_html(l.substr(2)) << "</li>\n";
      return;
    }
    if (in_list) { o << "</ul>\n"; in_list = false; }
    o << (in_para ? "\n" : "<p>") << inline_html(l);
    in_para = true;
  }
};

}  // namespace

std::string markdown_html(const std::string& md, const std::string& title) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << xml_escape(title) << "</title>\n"
    << "<style>body{font-family:sans-serif;max-width:1150px;margin:2em auto;padding:0 1em;line-height:1.4}"
       "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 7px;vertical-align:top}"
       "code,pre{font-family:monospace;background:#f4f4f4}pre{padding:.6em;overflow-x:auto}"
       "blockquote{border:2px solid #c77d00;background:#fff8e6;margin:1em 0;padding:.2em 1em}</style>\n</head><body>\n";
  std::istringstream in(md);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  block_writer w{o};
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (starts(l, "```")) {
      w.close();
      o << "<pre><code>";
      for (++i; i < lines.size() && !starts(lines[i], "```"); ++i) o << xml_escape(lines[i]) << "\n";
      o << "</code></pre>\n";
    } else if (starts(l, "|") && i + 1 < lines.size() && starts(lines[i + 1], "|---")) {
      w.close();
      o << "<table><tr>";
      for (const auto& c : table_cells(l)) o << "<th>" << inline_html(c) << "</th>";
      o << "</tr>\n";
      for (i += 2; i < lines.size() && starts(lines[i], "|"); ++i) {
        o << "<tr>";
        for (const auto& c : table_cells(lines[i])) o << "<td>" << inline_html(c) << "</td>";
        o << "</tr>\n";
      }
      o << "</table>\n";
      --i;
    } else if (starts(l, ">")) {
      w.close();
      o << "<blockquote>\n";
      block_writer q{o};
      for (; i < lines.size() && starts(lines[i], ">"); ++i) q.line(lines[i].size() > 1 ? lines[i].substr(lines[i][1] == ' ' ? 2 : 1) : "");
      q.close();
      o << "</blockquote>\n";
      --i;
    } else {
      w.line(l);
    }
  }
  w.close();
  o << "</body></html>\n";
  return o.str();
}

}  // namespace diskcert
