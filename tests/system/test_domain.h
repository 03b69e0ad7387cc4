// SPDX-License-Identifier: Apache-2.0
#pragma once

// The DDS domain of one test process.

namespace igmpc::test {

/// A DDS domain in 100..229 that no other test process on this machine is using, so that ctest
/// can run Fast DDS tests side by side without them hearing each other. The first call takes an
/// exclusive lock on /tmp/igmpc-test-domain-<id>.lock, trying the domains in turn from one
/// derived from the process id; later calls return the same domain. The lock is held until this
/// process and every child it started (they inherit the file) have exited, so a domain is free
/// again only when nothing of the test is left on it. Throws std::runtime_error when every
/// domain is held.
int testDomain();

}  // namespace igmpc::test
