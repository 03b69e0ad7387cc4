// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/html_page.h"

#include <algorithm>
#include <cctype>

#include "igmpc/core/error.h"
#include "igmpc/report/text_escaping.h"

namespace igmpc::report {
namespace {

// No '<' or '&' in here: the page stays well-formed XML.
constexpr std::string_view kStyle = R"(
:root { color-scheme: light; }
body { font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; color: #1a1a1a;
       background: #ffffff; margin: 0; padding: 24px 32px 48px; line-height: 1.45; }
main { max-width: 1120px; margin: 0 auto; }
h1 { font-size: 26px; margin: 0 0 4px; }
h2 { font-size: 19px; margin: 32px 0 10px; padding-bottom: 4px; border-bottom: 1px solid #d0d0d0; }
p.subtitle { margin: 0 0 16px; color: #555555; }
table { border-collapse: collapse; margin: 8px 0 18px; font-size: 14px; }
caption { caption-side: top; text-align: left; font-weight: bold; padding: 4px 0 6px; }
th, td { border: 1px solid #cfcfcf; padding: 4px 10px; text-align: left; vertical-align: top; }
th { background: #f1f3f5; }
tbody tr:nth-child(even) td { background: #fafafa; }
td.number, th.number { text-align: right; font-variant-numeric: tabular-nums; }
table.parameters th { font-weight: normal; background: #f1f3f5; min-width: 150px; }
table.parameters td { min-width: 150px; }
figure { margin: 12px 0 24px; }
figure svg { max-width: 100%; height: auto; display: block; }
figcaption { font-size: 14px; color: #444444; margin-top: 6px; }
nav { font-size: 14px; margin-bottom: 8px; }
nav a { margin-right: 14px; color: #0b5394; }
)";

std::string anchor(std::string_view heading) {
  std::string id = "section-";
  for (char c : heading) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (std::isalnum(u)) {
      id += static_cast<char>(std::tolower(u));
    } else if (id.back() != '-') {
      id += '-';
    }
  }
  while (id.back() == '-') id.pop_back();
  return id;
}

/// True if the cell reads as a number, so it is right-aligned.
bool numeric(std::string_view cell) {
  if (cell.empty()) return false;
  bool digit = false;
  for (char c : cell) {
    if (std::isdigit(static_cast<unsigned char>(c))) {
      digit = true;
    } else if (c != '-' && c != '+' && c != '.' && c != 'e' && c != 'E') {
      return false;
    }
  }
  return digit;
}

/// Throws InvalidArgument unless `path` is relative and stays inside the report's folder.
void checkRelativePath(const std::string& path, std::string_view where) {
  if (path.empty() || path.front() == '/' || path.find(':') != std::string::npos || path == ".." ||
      path.rfind("../", 0) == 0 || path.find("/../") != std::string::npos) {
    throw InvalidArgument(std::string(where) + ": \"" + path +
                          "\" is not a relative path inside the report's folder");
  }
}

std::string linkMarkup(const std::string& path, std::string_view text) {
  return "<a href=\"" + escapeXml(path) + "\">" + escapeXml(text) + "</a>";
}

}  // namespace

HtmlPage::HtmlPage(std::string_view title, std::string_view subtitle) : title_(title) {
  body_ += "<h1>" + escapeXml(title) + "</h1>\n";
  if (!subtitle.empty()) body_ += "<p class=\"subtitle\">" + escapeXml(subtitle) + "</p>\n";
}

void HtmlPage::heading(std::string_view heading) {
  body_ += "<h2 id=\"" + anchor(heading) + "\">" + escapeXml(heading) + "</h2>\n";
}

void HtmlPage::links(const std::vector<ReportLink>& links) {
  if (links.empty()) return;
  std::string paragraph = "<p class=\"files\">Files:";
  for (std::size_t i = 0; i < links.size(); ++i) {
    checkRelativePath(links[i].path, "HtmlPage::links");
    paragraph += std::string(i == 0 ? " " : ", ") + linkMarkup(links[i].path, links[i].text);
  }
  body_ += paragraph + "</p>\n";
}

void HtmlPage::paragraphs(std::string_view text) {
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find("\n\n", start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view paragraph = text.substr(start, end - start);
    if (paragraph.find_first_not_of(" \t\r\n") != std::string_view::npos) {
      body_ += "<p>" + escapeXml(paragraph) + "</p>\n";
    }
    start = end + 2;
  }
}

void HtmlPage::table(const ReportTable& table, std::string_view css_class) {
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    if (!table.header.empty() && table.rows[r].size() != table.header.size()) {
      throw InvalidArgument("report table \"" + table.caption + "\": row " + std::to_string(r) +
                            " has " + std::to_string(table.rows[r].size()) + " cells; expected " +
                            std::to_string(table.header.size()) + " (one per header column)");
    }
  }
  if (!table.links.empty() && table.links.size() != table.rows.size()) {
    throw InvalidArgument("report table \"" + table.caption + "\": links for " +
                          std::to_string(table.links.size()) + " rows; expected " +
                          std::to_string(table.rows.size()) + " (one list per row) or none");
  }
  // The link of cell (r, c), "" for none.
  auto linkOf = [&](std::size_t r, std::size_t c) -> std::string {
    if (table.links.empty() || c >= table.links[r].size()) return "";
    return table.links[r][c];
  };
  for (std::size_t r = 0; r < table.links.size(); ++r) {  // before anything is written
    for (const std::string& path : table.links[r]) {
      if (!path.empty()) checkRelativePath(path, "report table \"" + table.caption + "\"");
    }
  }
  body_ += "<table class=\"" + escapeXml(css_class) + "\">\n";
  if (!table.caption.empty()) body_ += "<caption>" + escapeXml(table.caption) + "</caption>\n";
  if (!table.header.empty()) {
    body_ += "<thead><tr>";
    for (const std::string& cell : table.header) body_ += "<th>" + escapeXml(cell) + "</th>";
    body_ += "</tr></thead>\n";
  }
  body_ += "<tbody>\n";
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    body_ += "<tr>";
    for (std::size_t c = 0; c < table.rows[r].size(); ++c) {
      const std::string& cell = table.rows[r][c];
      const std::string link = linkOf(r, c);
      body_ += (numeric(cell) ? "<td class=\"number\">" : "<td>") +
               (link.empty() ? escapeXml(cell) : linkMarkup(link, cell)) + "</td>";
    }
    body_ += "</tr>\n";
  }
  body_ += "</tbody>\n</table>\n";
}

void HtmlPage::parameters(const ReportParameters& parameters, std::string_view caption,
                          int pairs_per_row) {
  pairs_per_row = std::max(1, pairs_per_row);
  body_ += "<table class=\"parameters\">\n";
  if (!caption.empty()) body_ += "<caption>" + escapeXml(caption) + "</caption>\n";
  body_ += "<tbody>\n";
  const std::size_t per_row = static_cast<std::size_t>(pairs_per_row);
  const std::size_t rows = (parameters.size() + per_row - 1) / per_row;
  // Column-major, so the list reads top to bottom, then on in the next column pair.
  for (std::size_t r = 0; r < rows; ++r) {
    body_ += "<tr>";
    for (std::size_t c = 0; c < per_row; ++c) {
      const std::size_t index = c * rows + r;
      if (index < parameters.size()) {
        body_ += "<th scope=\"row\">" + escapeXml(parameters[index].first) + "</th><td>" +
                 escapeXml(parameters[index].second) + "</td>";
      } else {
        body_ += "<th></th><td></td>";
      }
    }
    body_ += "</tr>\n";
  }
  body_ += "</tbody>\n</table>\n";
}

void HtmlPage::figure(const ReportFigure& figure) {
  const std::size_t first = figure.svg.find_first_not_of(" \t\r\n");
  const std::size_t last = figure.svg.find_last_not_of(" \t\r\n");
  if (first == std::string::npos || figure.svg.compare(first, 4, "<svg") != 0 || last < 5 ||
      figure.svg.compare(last - 5, 6, "</svg>") != 0) {
    throw InvalidArgument("report figure \"" + figure.caption +
                          "\": expected one complete <svg>...</svg> element");
  }
  ++figures_;
  body_ += "<figure>\n" + figure.svg.substr(first, last - first + 1) + "\n";
  if (!figure.caption.empty()) {
    body_ += "<figcaption>Figure " + std::to_string(figures_) + ". " + escapeXml(figure.caption) +
             "</figcaption>\n";
  }
  body_ += "</figure>\n";
}

std::string HtmlPage::finish() {
  std::string page = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n";
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n";
  page += "<title>" + escapeXml(title_) + "</title>\n<style>" + std::string(kStyle) +
          "</style>\n</head>\n<body>\n<main>\n";
  page += body_;
  page += "</main>\n</body>\n</html>\n";
  body_.clear();
  return page;
}

}  // namespace igmpc::report
