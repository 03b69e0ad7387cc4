// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

namespace igmpc::bench {

/// Median of the finite values (NaN if none).
double median(std::vector<double> values);
/// The q-quantile (nearest rank) of the finite values (NaN if none).
double quantile(std::vector<double> values, double q);

}  // namespace igmpc::bench
