// SPDX-License-Identifier: Apache-2.0
#include "igmpc/build_info/build_info.h"

namespace igmpc {

std::string versionLine(std::string_view program) {
  const BuildInfo& info = buildInfo();
  std::string line(program);
  line += ' ';
  line += info.version;
  line += " (commit ";
  line += info.commit;
  line += ", ";
  line += info.tree;
  line += " tree, ";
  line += info.build_type;
  line += " build)";
  return line;
}

}  // namespace igmpc
