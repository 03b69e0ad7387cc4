// SPDX-License-Identifier: Apache-2.0
#include "igmpc/bench/sample_statistics.h"

#include <algorithm>
#include <cmath>

namespace igmpc::bench {

double median(std::vector<double> values) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
      values.end());
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 == 1 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

double quantile(std::vector<double> values, double q) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
      values.end());
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(q * static_cast<double>(values.size())) - 1.0;
  const std::size_t index =
      std::min(values.size() - 1, static_cast<std::size_t>(std::max(rank, 0.0)));
  return values[index];
}

}  // namespace igmpc::bench
