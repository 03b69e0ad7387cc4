// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "igmpc/core/ids.h"
#include "igmpc/dds/fastdds_options.h"
#include "igmpc/runtime/transport.h"

namespace igmpc::dds {

/// Transport over Fast DDS 2.9: one participant, one writer per advertised topic and one reader
/// per subscription, each with the QoS profile named after its topic. Samples that fail the wire
/// checks are dropped and counted; a handler's exception is caught and counted; Fast DDS's own
/// log goes to igmpc::log(). No Fast DDS type appears in this header.
class FastDdsTransport final : public runtime::Transport {
 public:
  /// Throws std::runtime_error if the profiles cannot be loaded or the participant not created.
  explicit FastDdsTransport(const FastDdsOptions& options);
  ~FastDdsTransport() override;

  void advertise(runtime::Topic topic) override;
  /// Throws std::runtime_error if the middleware refuses the write.
  void publish(const runtime::Sample& sample) override;
  runtime::SubscriptionId subscribe(runtime::Topic topic, runtime::SampleHandler handler) override;
  /// A filter on a robot reads through a content-filtered topic ("robot = <id>"), which Fast DDS
  /// evaluates at the writer where it can, so the other robots' samples are not delivered.
  runtime::SubscriptionId subscribe(runtime::Topic topic, const runtime::SampleFilter& filter,
                                    runtime::SampleHandler handler) override;
  void unsubscribe(runtime::SubscriptionId subscription) override;
  bool flush(std::chrono::milliseconds timeout) override;
  const runtime::DropCounters& drops() const override;
  runtime::DiscoveryCounts discoveryCounts() const override;
  /// With partitions (DDS-Security) each reader matches the writers of its one partition: the
  /// readers of one subscription count together there.
  std::optional<int> matchedWriters(runtime::Topic topic) const override;
  /// A new DomainParticipant with the same QoS, writers, readers and handlers, made before the
  /// old one is deleted (so with new ports); the new writers write the durable keep-all history
  /// again. Also done by the transport itself when the process was stalled for longer than its
  /// participant lease (a SIGSTOP, a paused VM): its peers have dropped it, and may hold its
  /// shared-memory ports as broken.
  void rejoin() override;

  /// Readers currently matched by the writer of `topic` (0 if it has none).
  int matchedReaders(runtime::Topic topic) const;

  /// What options.datagram_faults did so far (all zero when they are off). The destructor logs
  /// the final counts (info) when they are on.
  DatagramFaultCounts datagramFaults() const;

 private:
  // The stall watch's thread: rejoins after a gap in its own wake-ups longer than `lease`.
  void watchForStalls(std::chrono::nanoseconds lease);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace igmpc::dds
