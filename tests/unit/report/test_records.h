// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <string>

#include "igmpc/mission/mission_record.h"

namespace igmpc::report::testing {

/// Two UAVs circling for 60 steps over four targets: three detected (information matrices with
/// horizontal and vertical correlation), one never detected; zones shrink (initial, at steps 15,
/// 30 and 45, final); a finite area.
MissionRecord geolocationRecord();

/// One robot wandering for 200 steps in a 20 m box with its drifting estimated path; twenty
/// features, of which the robot never saw the last five.
MissionRecord splamRecord();

/// Row-major values of a square matrix.
std::vector<double> rowMajor(const Eigen::MatrixXd& matrix);

/// Number of non-overlapping occurrences of `needle` in `text`.
int countOccurrences(const std::string& text, const std::string& needle);

/// Value of the attribute `name` of the first element whose start tag contains `marker`
/// (e.g. `data-target="2"`), or "" if there is none.
std::string attributeOf(const std::string& markup, const std::string& marker,
                        const std::string& name);

/// Every start tag `<name ...>` in `markup` that contains all of `required` (e.g. a class and a
/// data-target attribute), as written.
std::vector<std::string> startTags(const std::string& markup, const std::string& name,
                                   const std::vector<std::string>& required = {});

}  // namespace igmpc::report::testing
