// SPDX-License-Identifier: Apache-2.0
#include "services/viewer/view_publisher.h"

#include <algorithm>

#include "igmpc/viewer/foxglove_channels.h"
#include "igmpc/viewer/foxglove_scene.h"
#include "igmpc/viewer/view_json.h"

namespace igmpc::viewer {
namespace {

std::uint64_t unixNanosecondsNow() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

}  // namespace

double unixSecondsNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

ViewPublisher::ViewPublisher(MissionView& view, ViewerServer& server,
                             std::chrono::milliseconds snapshot_period)
    : view_(view), server_(server), snapshot_period_(snapshot_period) {}

void ViewPublisher::publish(bool force_snapshot) {
  const std::uint64_t stamp = unixNanosecondsNow();
  // The scene is the costliest message (22 ms for 16 UAVs and 100 targets): only for a listener.
  const bool scene = server_.subscribed(FoxgloveChannel::kScene);
  for (int step : view_.takeCompletedSteps()) {
    for (const FoxgloveMessage& message : stepMessages(view_, step, stamp, scene)) {
      server_.publishFoxglove(message.channel, message.payload.dump(), stamp);
    }
    newest_step_published_ = std::max(newest_step_published_, step);
    ++steps_published_;
  }
  bool plans_arrived = false;
  for (int step : view_.takeCompletedPlanSteps()) {
    server_.publishFoxglove(FoxgloveChannel::kPlans, plansJson(view_, step).dump(), stamp);
    plans_arrived = true;
  }
  // The plans of a step come after its estimate: the 3D scene shows them without waiting a step.
  if (scene && plans_arrived && newest_step_published_ >= 0) {
    server_.publishFoxglove(FoxgloveChannel::kScene,
                            sceneUpdateJson(view_, newest_step_published_, stamp).dump(), stamp);
  }
  const Clock::time_point now = Clock::now();
  if (now - last_health_ >= std::chrono::seconds(1)) {
    server_.publishFoxglove(FoxgloveChannel::kHealth, healthJson(view_, unixSecondsNow()).dump(),
                            stamp);
    last_health_ = now;
  }
  const bool changed = view_.version() != snapshot_version_;
  if (changed && (force_snapshot || now - last_snapshot_ >= snapshot_period_)) {
    server_.publishSnapshot(snapshotJson(view_, unixSecondsNow()).dump());
    snapshot_version_ = view_.version();
    last_snapshot_ = now;
  }
}

}  // namespace igmpc::viewer
