// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "igmpc/report/report_content.h"

namespace igmpc::report {

/// Builds one self-contained HTML page: inline CSS and SVG, nothing fetched, no script. The
/// markup is also well-formed XML (void elements self-closed, no named entities beyond XML's), so
/// XML tools can check it. All text is escaped.
class HtmlPage {
 public:
  /// Starts the page; `title` is the <title> and the <h1>, `subtitle` a line under it.
  HtmlPage(std::string_view title, std::string_view subtitle);

  /// An <h2> section heading with an id derived from `heading` for in-page links.
  void heading(std::string_view heading);
  /// Paragraphs of plain text, split at blank lines.
  void paragraphs(std::string_view text);
  /// Cells with a path in `table.links` are links. Throws InvalidArgument if a row's cell count
  /// differs from the header's, if `links` has another number of rows, or for a link that is not
  /// a relative path inside the report's folder (names the caption).
  void table(const ReportTable& table, std::string_view css_class = "data");
  /// (name, value) pairs as a table of `pairs_per_row` name/value column pairs, values
  /// left-aligned (they are mixed text and numbers).
  void parameters(const ReportParameters& parameters, std::string_view caption,
                  int pairs_per_row = 1);
  /// One paragraph of links to files beside the page ("Files: a, b"). Throws InvalidArgument for
  /// a path that is not relative (absolute, with a scheme such as "javascript:", or with "..").
  void links(const std::vector<ReportLink>& links);
  /// Throws InvalidArgument if figure.svg is not one <svg> element.
  void figure(const ReportFigure& figure);

  /// The finished document.
  std::string finish();

 private:
  std::string body_;
  std::string title_;
  int figures_ = 0;
};

}  // namespace igmpc::report
