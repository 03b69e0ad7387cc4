// SPDX-License-Identifier: Apache-2.0
#include "subcommand_registry.h"

#include <algorithm>

namespace igmpc::cli {

SubcommandRegistry& SubcommandRegistry::instance() {
  static SubcommandRegistry registry;
  return registry;
}

void SubcommandRegistry::add(const std::string& name, SubcommandAdder adder) {
  for (const Entry& entry : entries_) {
    if (entry.name == name) throw std::logic_error("subcommand '" + name + "' registered twice");
  }
  entries_.push_back({name, adder});
  std::sort(entries_.begin(), entries_.end(),
            [](const Entry& a, const Entry& b) { return a.name < b.name; });
}

void SubcommandRegistry::addAllTo(CLI::App& app) const {
  for (const Entry& entry : entries_) entry.adder(app);
}

}  // namespace igmpc::cli
