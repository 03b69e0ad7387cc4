// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/resource_usage.h"

#include <sys/resource.h>

namespace igmpc::runtime {
namespace {

double seconds(const timeval& time) {
  return static_cast<double>(time.tv_sec) + 1e-6 * static_cast<double>(time.tv_usec);
}

}  // namespace

ResourceUsage resourceUsage() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return {};
  return {usage.ru_maxrss, seconds(usage.ru_utime), seconds(usage.ru_stime)};
}

}  // namespace igmpc::runtime
