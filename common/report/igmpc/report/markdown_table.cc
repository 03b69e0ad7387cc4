// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/markdown_table.h"

namespace igmpc {

std::string markdownTable(const ReportTable& table, std::size_t first_right_aligned) {
  std::string text;
  if (!table.caption.empty()) text += "**" + table.caption + "**\n\n";
  text += "|";
  for (const std::string& cell : table.header) text += " " + cell + " |";
  text += "\n|";
  for (std::size_t i = 0; i < table.header.size(); ++i) {
    text += i < first_right_aligned ? "---|" : "---:|";
  }
  text += "\n";
  for (const auto& row : table.rows) {
    text += "|";
    for (const std::string& cell : row) text += " " + cell + " |";
    text += "\n";
  }
  return text + "\n";
}

}  // namespace igmpc
