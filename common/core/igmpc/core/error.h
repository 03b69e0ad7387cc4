// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdexcept>
#include <string>

namespace igmpc {

/// Thrown on misuse of the library: a precondition the caller broke (wrong sizes, unknown ids,
/// invalid options). The message says what was expected. Expected outcomes such as an
/// infeasible plan are statuses, not exceptions.
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace igmpc
