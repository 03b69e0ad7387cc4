// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace igmpc {

/// A table for a report: every row has as many cells as the header (cells are plain text and
/// are escaped).
struct ReportTable {
  std::string caption{};
  std::vector<std::string> header{};
  std::vector<std::vector<std::string>> rows{};
  /// Optional links, shaped like `rows`: a non-empty path (relative to the report's folder, as
  /// ReportLink's) makes its cell a link to that file. Empty: no links.
  std::vector<std::vector<std::string>> links{};
};

/// A figure for a report: `svg` is a complete <svg> element (e.g. from lineChartSvg()),
/// inserted as markup; the caption is plain text.
struct ReportFigure {
  std::string caption{};
  std::string svg{};
};

/// A file beside a report, linked from it: `text` shown, `path` relative to the report's folder.
struct ReportLink {
  std::string text{};
  std::string path{};
};

/// (name, value) pairs shown as a two-column table, e.g. a scenario's parameters.
using ReportParameters = std::vector<std::pair<std::string, std::string>>;

/// What a caller adds to a run report beyond the record itself.
struct ReportExtras {
  ReportParameters parameters{};  ///< Shown as the "Parameters" table.
  std::vector<ReportTable> tables{};
  std::vector<ReportFigure> figures{};
  std::string notes{};  ///< Free text shown as paragraphs (blank lines separate them).
};

}  // namespace igmpc
