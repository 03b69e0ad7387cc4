#include "igmpc/dds/stop_signal.h"

#include <atomic>
#include <csignal>

namespace igmpc::dds {
namespace {

std::atomic<bool> stop_flag{false};
static_assert(std::atomic<bool>::is_always_lock_free);

void onStopSignal(int) { stop_flag.store(true); }

}  // namespace

void installStopSignalHandlers() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool stopRequested() { return stop_flag.load(); }
void requestStop() { stop_flag.store(true); }
void resetStop() { stop_flag.store(false); }

}  // namespace igmpc::dds
