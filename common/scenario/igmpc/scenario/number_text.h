// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <charconv>
#include <cmath>
#include <string>

namespace igmpc {

/// The shortest text that reads back as exactly `value` ("120", "0.1", "1e-09"), and "nan",
/// "inf" or "-inf" for non-finite values: what error messages quote back to the user.
inline std::string numberText(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

}  // namespace igmpc
