// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdexcept>
#include <string>

#include "igmpc/runtime/drop_counters.h"

namespace igmpc::runtime {

/// An incoming sample that must not be used; `reason` is counted, the message logged.
class InvalidSample : public std::runtime_error {
 public:
  InvalidSample(DropReason reason, const std::string& message)
      : std::runtime_error(message), reason_(reason) {}
  DropReason reason() const { return reason_; }

 private:
  DropReason reason_;
};

}  // namespace igmpc::runtime
