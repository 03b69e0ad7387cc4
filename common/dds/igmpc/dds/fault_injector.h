// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <chrono>
#include <memory>

#include "igmpc/dds/fastdds_options.h"
#include "igmpc/runtime/samples.h"

namespace igmpc::dds {

/// Test support: publishes contributions on the real Fast DDS topic, including ones no correct
/// agent sends (wrong sizes the core types cannot even hold), to prove that receivers count and
/// drop them. Its own participant, with the topic's QoS profile; with options.security_dir, an
/// identity of that folder (or of another CA's), and its writer in options.partition.
class FaultInjector {
 public:
  explicit FaultInjector(const FastDdsOptions& options);
  FaultInjector(const FaultInjector&) = delete;
  FaultInjector& operator=(const FaultInjector&) = delete;
  ~FaultInjector();

  /// Publishes `sample` as it is (NaN, unknown ids and old steps are representable).
  void publishContribution(const runtime::ContributionSample& sample);
  /// Publishes `sample` with its information truncated or padded to `information_numbers`
  /// numbers instead of 9 (at most 9: the wire bound).
  void publishContributionWithInformationSize(const runtime::ContributionSample& sample,
                                              int information_numbers);

  /// Waits until `count` readers matched the contribution writer, at most `timeout`.
  bool waitForReaders(int count, std::chrono::milliseconds timeout);
  /// Waits until every matched reader acknowledged, at most `timeout`. Fast DDS 2.9 may report a
  /// reader matched a few milliseconds ago as having acknowledged samples it has not received
  /// yet: to be sure a reader got them, stay until it unmatches (waitUntilUnmatched).
  bool flush(std::chrono::milliseconds timeout);
  /// Readers matched now.
  int matchedReaders() const;
  /// Waits until no reader is matched any more (the receivers ended), at most `timeout`.
  bool waitUntilUnmatched(std::chrono::milliseconds timeout);

 private:
  // The topic, publisher (in options.partition) and writer; throws std::runtime_error if
  // refused (for example by access control).
  void createWriter(const FastDdsOptions& options);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace igmpc::dds
