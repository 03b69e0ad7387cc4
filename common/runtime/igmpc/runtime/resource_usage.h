// SPDX-License-Identifier: Apache-2.0
#pragma once

namespace igmpc::runtime {

/// What this process has used of the machine so far (getrusage, RUSAGE_SELF: every thread,
/// Fast DDS's included), for the process reports of the runtime.
struct ResourceUsage {
  long peak_rss_kib = -1;         ///< Peak resident set size (ru_maxrss) [KiB]; -1 if unknown.
  double user_cpu_seconds = 0;    ///< CPU time in user mode [s].
  double system_cpu_seconds = 0;  ///< CPU time in the kernel on its behalf [s].
};

ResourceUsage resourceUsage();

}  // namespace igmpc::runtime
