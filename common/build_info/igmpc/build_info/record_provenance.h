// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>

#include "igmpc/mission/record_provenance.h"

namespace igmpc {

/// The provenance of a record this process makes: this build's version, commit, tree and type,
/// its command line (from /proc/self/cmdline) and the time it started (the first call), with the
/// scenario file's path, text and the overrides given.
RecordProvenance recordProvenance(std::string scenario_path, std::string scenario_text,
                                  std::string overrides);

}  // namespace igmpc
