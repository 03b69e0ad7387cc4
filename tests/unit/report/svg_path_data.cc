// SPDX-License-Identifier: Apache-2.0
#include "svg_path_data.h"

#include <cctype>
#include <cstdlib>

namespace igmpc::report::testing {

std::vector<PathCommand> pathCommands(const std::string& d) {
  std::vector<PathCommand> commands;
  const char* cursor = d.c_str();
  while (*cursor != '\0') {
    if (std::isalpha(static_cast<unsigned char>(*cursor))) {
      commands.push_back({*cursor, {}});
      ++cursor;
    } else if (*cursor == ' ' || *cursor == ',') {
      ++cursor;
    } else {
      char* end = nullptr;
      const double value = std::strtod(cursor, &end);
      if (end == cursor || commands.empty()) return {};  // not a path SvgWriter writes
      commands.back().numbers.push_back(value);
      cursor = end;
    }
  }
  return commands;
}

}  // namespace igmpc::report::testing
