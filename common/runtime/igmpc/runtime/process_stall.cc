// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/process_stall.h"

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "igmpc/logging.h"

namespace igmpc::runtime {
namespace {

constexpr auto kWakePeriod = std::chrono::milliseconds(100);

class StallWatch {
 public:
  StallWatch() : thread_([this](std::stop_token stop) { watch(stop); }) {}

  Clock::time_point lastEnd() const {
    // Resumed, but the watch thread has not woken since: the stall ends now.
    const Clock::time_point now = Clock::now();
    if (now - at(last_wake_) > kStallThreshold) return now;
    return at(last_end_);
  }

 private:
  static Clock::time_point at(const std::atomic<Clock::rep>& ticks) {
    return Clock::time_point(Clock::duration(ticks.load()));
  }

  void watch(const std::stop_token& stop) {
    std::mutex mutex;
    std::condition_variable_any wake;
    std::unique_lock lock(mutex);
    while (!stop.stop_requested()) {
      wake.wait_for(lock, stop, kWakePeriod, [] { return false; });
      const Clock::time_point now = Clock::now();
      const Clock::duration gap = now - at(last_wake_);
      if (gap > kStallThreshold) {
        last_end_.store(now.time_since_epoch().count());
        log()->warn(
            "this process was stalled for {:.1f} s (stopped or starved): its peers' "
            "silence counts only from now on",
            std::chrono::duration<double>(gap).count());
      }
      last_wake_.store(now.time_since_epoch().count());
    }
  }

  std::atomic<Clock::rep> last_end_{0};
  std::atomic<Clock::rep> last_wake_{Clock::now().time_since_epoch().count()};
  std::jthread thread_;  // last: starts once the members it uses exist
};

StallWatch& stallWatch() {
  static StallWatch watch;
  return watch;
}

}  // namespace

Clock::time_point lastStallEnd() { return stallWatch().lastEnd(); }

void watchProcessStalls() { stallWatch(); }

}  // namespace igmpc::runtime
