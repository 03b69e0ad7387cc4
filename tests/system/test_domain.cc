// SPDX-License-Identifier: Apache-2.0
#include "test_domain.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

namespace igmpc::test {
namespace {

constexpr int kFirstDomain = 100;
constexpr int kDomains = 130;  // Fast DDS's UDP port formula allows domains up to 232

/// Locks the domain's file, or returns false if another process holds it. The descriptor is
/// left open on success (and not close-on-exec): that is the lock.
bool lockDomain(int domain) {
  const std::string path = "/tmp/igmpc-test-domain-" + std::to_string(domain) + ".lock";
  const int fd = ::open(path.c_str(), O_CREAT | O_RDWR, 0666);
  if (fd < 0) return false;
  if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return true;
  ::close(fd);
  return false;
}

int lockFreeDomain() {
  const int start = static_cast<int>(::getpid() % kDomains);
  for (int i = 0; i < kDomains; ++i) {
    const int domain = kFirstDomain + (start + i) % kDomains;
    if (lockDomain(domain)) return domain;
  }
  throw std::runtime_error("testDomain: every DDS domain from " + std::to_string(kFirstDomain) +
                           " to " + std::to_string(kFirstDomain + kDomains - 1) +
                           " is locked by another test process (/tmp/igmpc-test-domain-*.lock)");
}

}  // namespace

int testDomain() {
  static const int domain = lockFreeDomain();
  return domain;
}

}  // namespace igmpc::test
