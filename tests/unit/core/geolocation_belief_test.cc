// SPDX-License-Identifier: Apache-2.0
#include "igmpc/estimation/geolocation_belief.h"

#include <gtest/gtest.h>

#include "igmpc/core/error.h"

namespace igmpc {
namespace {

TargetBelief target(int id, double information) {
  TargetBelief result;
  result.id = TargetId(id);
  result.estimate = Eigen::Vector3d(id, 0.0, 0.0);
  result.information = information * Eigen::Matrix3d::Identity();
  return result;
}

TEST(GeolocationBelief, KeepsTargetsSortedById) {
  GeolocationBelief belief({target(5, 1.0), target(2, 1.0)});
  belief.insert(target(3, 1.0));
  ASSERT_EQ(belief.size(), 3u);
  EXPECT_EQ(belief.targets()[0].id, TargetId(2));
  EXPECT_EQ(belief.targets()[1].id, TargetId(3));
  EXPECT_EQ(belief.targets()[2].id, TargetId(5));
  EXPECT_EQ(belief.at(TargetId(3)).estimate.x(), 3.0);
  EXPECT_EQ(belief.find(TargetId(4)), nullptr);
  EXPECT_FALSE(belief.contains(TargetId(4)));
}

TEST(GeolocationBelief, RejectsDuplicateAndUnknownIds) {
  EXPECT_THROW(GeolocationBelief({target(1, 1.0), target(1, 2.0)}), InvalidArgument);
  GeolocationBelief belief({target(1, 1.0)});
  EXPECT_THROW(belief.insert(target(1, 3.0)), InvalidArgument);
  EXPECT_THROW(belief.at(TargetId(9)), InvalidArgument);
  EXPECT_THROW(belief.mutableAt(TargetId(9)), InvalidArgument);
}

TEST(GeolocationBelief, CovarianceIsTheInverseOfTheInformation) {
  TargetBelief belief = target(1, 1.0);
  belief.information << 4.0, 1.0, 0.0,  //
      1.0, 3.0, 0.5,                    //
      0.0, 0.5, 2.0;
  EXPECT_TRUE(
      (belief.covariance() * belief.information).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
}

}  // namespace
}  // namespace igmpc
