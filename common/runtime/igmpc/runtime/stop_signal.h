// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>

namespace igmpc::runtime {

/// Installs SIGINT and SIGTERM handlers that only raise a flag, so every runtime loop can end
/// cleanly (close its DDS entities, flush, write its files) instead of dying mid-step.
void installStopSignalHandlers();

/// True once SIGINT or SIGTERM arrived, or requestStop() was called.
bool stopRequested();

/// The flag stopRequested() reads, for Deadline::cancelledBy: planning ends at a stop request.
const std::atomic<bool>* stopFlag();

/// The first of SIGINT and SIGTERM that arrived, 0 if none did: runProcess exits 130 after a
/// SIGINT (Ctrl-C), the exit-code convention of README.md.
int stopSignal();

/// Raises the flag from code (tests, or a runtime that decides to end).
void requestStop();

/// Lowers the flag again (tests that run several missions in one process).
void resetStop();

}  // namespace igmpc::runtime
