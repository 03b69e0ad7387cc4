// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/number_format.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "igmpc/core/error.h"

namespace igmpc::report {
namespace {

/// Removes the trailing zeros of a positional number's fraction (and a dangling '.').
std::string trimFraction(std::string text) {
  if (text.find('.') == std::string::npos) return text;
  while (!text.empty() && text.back() == '0') text.pop_back();
  if (!text.empty() && text.back() == '.') text.pop_back();
  return text;
}

std::string printed(const char* format, int precision, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, precision, value);
  return buffer;
}

std::string withoutNegativeZero(std::string text) {
  if (text == "-0") return "0";
  return text;
}

/// "1.50e-07" -> "1.5e-7".
std::string compactScientific(double value, int significant) {
  std::string text = printed("%.*e", significant - 1, value);
  const std::size_t e = text.find('e');
  std::string mantissa = trimFraction(text.substr(0, e));
  const int exponent = std::atoi(text.c_str() + e + 1);
  return mantissa + "e" + std::to_string(exponent);
}

}  // namespace

std::string formatNumber(double value, int significant) {
  if (significant < 1 || significant > 17) {
    throw InvalidArgument("formatNumber: significant digits must be in [1, 17], got " +
                          std::to_string(significant));
  }
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == 0.0) return "0";
  const double magnitude = std::abs(value);
  if (magnitude < 1e-3 || magnitude >= 1e6) return compactScientific(value, significant);
  // Round to the significant digits first: 999999.7 with 4 digits is 1e6.
  const double rounded = std::stod(printed("%.*e", significant - 1, value));
  if (std::abs(rounded) >= 1e6) return compactScientific(value, significant);
  const int leading = static_cast<int>(std::floor(std::log10(std::abs(rounded))));
  const int decimals = std::max(0, significant - 1 - leading);
  return withoutNegativeZero(trimFraction(printed("%.*f", decimals, rounded)));
}

std::string formatFixed(double value, int decimals) {
  if (!std::isfinite(value)) return formatNumber(value);
  return withoutNegativeZero(trimFraction(printed("%.*f", std::max(0, decimals), value)));
}

std::string formatTick(double value, double step) {
  step = std::abs(step);
  if (!std::isfinite(value) || !std::isfinite(step) || step == 0.0) return formatNumber(value);
  if (std::abs(value) < step * 1e-9) return "0";
  if (std::abs(value) >= 1e6 || step < 1e-4) return formatNumber(value, 3);
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  return formatFixed(value, decimals);
}

std::string svgNumber(double value) { return formatFixed(value, 2); }

std::string powerOfTenLabel(int exponent) {
  static const char* const kDigits[] = {"\u2070", "\u00B9", "\u00B2", "\u00B3", "\u2074",
                                        "\u2075", "\u2076", "\u2077", "\u2078", "\u2079"};
  std::string label = "10";
  if (exponent < 0) label += "\u207B";
  for (char digit : std::to_string(std::abs(exponent))) label += kDigits[digit - '0'];
  return label;
}

}  // namespace igmpc::report
