// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/stop_signal.h"

#include <atomic>
#include <csignal>

namespace igmpc::runtime {
namespace {

std::atomic<bool> stop_flag{false};
std::atomic<int> first_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free);
static_assert(std::atomic<int>::is_always_lock_free);

void onStopSignal(int signal) {
  int none = 0;
  first_signal.compare_exchange_strong(none, signal);
  stop_flag.store(true);
}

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
const std::atomic<bool>* stopFlag() { return &stop_flag; }
void requestStop() { stop_flag.store(true); }
int stopSignal() { return first_signal.load(); }
void resetStop() {
  stop_flag.store(false);
  first_signal.store(0);
}

}  // namespace igmpc::runtime
