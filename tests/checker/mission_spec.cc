// SPDX-License-Identifier: Apache-2.0
#include "mission_spec.h"

namespace igmpc::check {

MissionSpec missionSpecOf(const GeolocationMissionConfig& config) {
  MissionSpec spec;
  spec.step_seconds = config.step_seconds;
  spec.safety_distance = config.safety_distance;
  spec.area_min = config.area.min_corner;
  spec.area_max = config.area.max_corner;
  spec.ground_height = config.initialisation.ground_height;
  spec.ground_height_stddev = config.initialisation.ground_height_stddev;
  spec.regulariser = config.initialisation.regulariser;
  for (const GeolocationUavConfig& uav : config.uavs) {
    spec.uavs.push_back({uav.id.value, uav.model.speed, uav.model.bank_limit,
                         uav.model.roll_rate_limit, uav.camera.half_field_of_view,
                         uav.camera.bearing_stddev, uav.camera.elevation_stddev});
  }
  for (const GeolocationTargetConfig& target : config.targets) {
    spec.targets.push_back({target.id.value, target.position, target.known_at_start,
                            target.prior_stddev_horizontal, target.prior_stddev_vertical});
  }
  return spec;
}

}  // namespace igmpc::check
