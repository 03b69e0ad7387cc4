// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>

namespace igmpc::report {

/// `value` with `significant` significant digits and no trailing zeros: 0.00123 -> "0.00123",
/// 1234.5678 -> "1235", 1.5e-7 -> "1.5e-7". Values with magnitude in [1e-3, 1e6) are printed in
/// positional notation, others in scientific notation; NaN is "NaN", infinities "inf"/"-inf".
/// Throws InvalidArgument if `significant` is not in [1, 17].
std::string formatNumber(double value, int significant = 4);

/// `value` with exactly up to `decimals` decimals, trailing zeros removed, never "-0".
std::string formatFixed(double value, int decimals);

/// The label of an axis tick at `value` on an axis whose ticks are `step` apart: just enough
/// decimals to tell neighbouring ticks apart (step 0.5 -> 1 decimal, step 20 -> none);
/// scientific notation when the magnitude is >= 1e6 or the step < 1e-4.
std::string formatTick(double value, double step);

/// A coordinate or length in SVG user units (pixels): at most 2 decimals, no trailing zeros.
std::string svgNumber(double value);

/// 10 to the integer power `exponent` written with Unicode superscripts, e.g. "10⁻³".
std::string powerOfTenLabel(int exponent);

}  // namespace igmpc::report
