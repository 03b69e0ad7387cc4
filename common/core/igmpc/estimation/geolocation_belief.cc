// SPDX-License-Identifier: Apache-2.0
#include "igmpc/estimation/geolocation_belief.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <string>

#include "igmpc/core/error.h"

namespace igmpc {

Eigen::Matrix3d TargetBelief::covariance() const {
  return information.ldlt().solve(Eigen::Matrix3d::Identity());
}

GeolocationBelief::GeolocationBelief(std::vector<TargetBelief> targets)
    : targets_(std::move(targets)) {
  std::sort(targets_.begin(), targets_.end(),
            [](const TargetBelief& a, const TargetBelief& b) { return a.id < b.id; });
  for (std::size_t i = 1; i < targets_.size(); ++i) {
    if (targets_[i - 1].id == targets_[i].id) {
      throw InvalidArgument("GeolocationBelief: duplicate target id " +
                            std::to_string(targets_[i].id.value));
    }
  }
}

const TargetBelief* GeolocationBelief::find(TargetId id) const {
  auto it = std::lower_bound(targets_.begin(), targets_.end(), id,
                             [](const TargetBelief& t, TargetId key) { return t.id < key; });
  return (it != targets_.end() && it->id == id) ? &*it : nullptr;
}

const TargetBelief& GeolocationBelief::at(TargetId id) const {
  const TargetBelief* target = find(id);
  if (target == nullptr) {
    throw InvalidArgument("GeolocationBelief: unknown target id " + std::to_string(id.value));
  }
  return *target;
}

TargetBelief& GeolocationBelief::mutableAt(TargetId id) {
  return const_cast<TargetBelief&>(at(id));
}

void GeolocationBelief::insert(const TargetBelief& target) {
  if (contains(target.id)) {
    throw InvalidArgument("GeolocationBelief: target id " + std::to_string(target.id.value) +
                          " already present");
  }
  auto it = std::lower_bound(targets_.begin(), targets_.end(), target.id,
                             [](const TargetBelief& t, TargetId key) { return t.id < key; });
  targets_.insert(it, target);
}

}  // namespace igmpc
