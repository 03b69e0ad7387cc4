// SPDX-License-Identifier: Apache-2.0
#pragma once

namespace igmpc::runtime {

/// The peak resident set size of this process so far [KiB] (getrusage's ru_maxrss), for the
/// process reports of the runtime.
long peakResidentSetKib();

}  // namespace igmpc::runtime
