// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/peak_memory.h"

#include <sys/resource.h>

namespace igmpc::runtime {

long peakResidentSetKib() {
  rusage usage{};
  return getrusage(RUSAGE_SELF, &usage) == 0 ? usage.ru_maxrss : -1;
}

}  // namespace igmpc::runtime
