// SPDX-License-Identifier: Apache-2.0
// Datagram faults (delay, duplication, reordering) in the Fast DDS UDP transport: two
// participants of this process, whose reliable protocol must repair what the faults do.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "igmpc/core/error.h"
#include "igmpc/dds/fastdds_transport.h"
#include "igmpc/runtime/contribution_ledger.h"
#include "test_domain.h"

namespace igmpc::dds {
namespace {

using namespace runtime;  // NOLINT: the adapter is tested with the runtime types it carries

constexpr int kSamples = 200;

FastDdsOptions faultyUdpOptions(const std::string& name) {
  FastDdsOptions options;
  options.domain_id = test::testDomain();
  options.profiles_file = IGMPC_SOURCE_DIR "/deploy/fastdds_profiles.xml";
  options.participant_profile = "igmpc_participant_udp";
  options.participant_name = name;
  options.datagram_faults.delay_ms = 20;
  options.datagram_faults.duplicate = 0.5;
  options.datagram_faults.reorder = 0.3;
  options.datagram_faults.seed = 7;
  return options;
}

ContributionSample contribution(int index) {
  ContributionSample sample;
  sample.sequence_number = firstSequenceNumber(1) + index;
  sample.contribution.robot = RobotId(0);
  sample.contribution.target = TargetId(index % 3);
  sample.contribution.step = 1;
  sample.contribution.information = Eigen::Matrix3d::Identity() * (1.0 + index);
  sample.contribution.information_vector << index, -index, 0.5 * index;
  return sample;
}

/// The sequence numbers of the contributions delivered, in delivery order.
class NumberCollector {
 public:
  SampleHandler handler() {
    return [this](const Sample& sample) {
      const std::lock_guard lock(mutex_);
      numbers_.push_back(std::get<ContributionSample>(sample).sequence_number);
    };
  }
  bool waitFor(std::size_t count, std::chrono::seconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      if (numbers().size() >= count) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }
  std::vector<std::int64_t> numbers() {
    const std::lock_guard lock(mutex_);
    return numbers_;
  }

 private:
  std::mutex mutex_;
  std::vector<std::int64_t> numbers_;
};

TEST(DatagramFaultTransport, ReliableTopicDeliversEverySampleOnceAndInOrder) {
  FastDdsTransport writer(faultyUdpOptions("igmpc-datagram-fault-writer"));
  FastDdsTransport reader(faultyUdpOptions("igmpc-datagram-fault-reader"));
  NumberCollector delivered;
  reader.subscribe(Topic::kContribution, delivered.handler());
  // Reliable, transient local, keep all. Written after the match, one datagram each (before
  // it, the history would go out in a few large datagrams).
  writer.advertise(Topic::kContribution);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (writer.matchedReaders(Topic::kContribution) < 1 &&
         std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(writer.matchedReaders(Topic::kContribution), 1);
  for (int i = 0; i < kSamples; ++i) writer.publish(contribution(i));
  ASSERT_TRUE(delivered.waitFor(kSamples, std::chrono::seconds(60)))
      << delivered.numbers().size() << " of " << kSamples << " delivered";
  EXPECT_TRUE(writer.flush(std::chrono::seconds(10)));
  // Copies still queued in the faulty transport (20 ms) would arrive meanwhile.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));

  std::vector<std::int64_t> expected;
  for (int i = 0; i < kSamples; ++i) expected.push_back(contribution(i).sequence_number);
  EXPECT_EQ(delivered.numbers(), expected);

  const DatagramFaultCounts writer_counts = writer.datagramFaults();
  const DatagramFaultCounts reader_counts = reader.datagramFaults();
  for (const DatagramFaultCounts& counts : {writer_counts, reader_counts}) {
    EXPECT_GT(counts.received, 0);
    EXPECT_GT(counts.delayed, 0);
    EXPECT_GT(counts.duplicated, 0);
    EXPECT_GT(counts.reordered, 0);
    EXPECT_LE(counts.delayed, counts.received);
  }
  std::cout << "[ measured ] reader: " << reader_counts.received << " received, "
            << reader_counts.delayed << " delayed, " << reader_counts.duplicated << " duplicated, "
            << reader_counts.reordered << " reordered; writer: " << writer_counts.received
            << " received, " << writer_counts.duplicated << " duplicated, "
            << writer_counts.reordered << " reordered\n";
}

TEST(DatagramFaultTransport, WithoutFaultsNothingIsCounted) {
  FastDdsOptions options = faultyUdpOptions("igmpc-datagram-fault-off");
  options.datagram_faults = {};
  const FastDdsTransport transport(options);
  EXPECT_EQ(transport.datagramFaults().received, 0);
}

TEST(DatagramFaultTransport, FaultsWithSharedMemoryAreRefusedNamingTheProfile) {
  FastDdsOptions options = faultyUdpOptions("igmpc-datagram-fault-shm");
  options.participant_profile = "igmpc_participant";
  try {
    const FastDdsTransport transport(options);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("igmpc_participant_udp"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(DatagramFaultTransport, ProbabilityOutsideZeroToOneIsRefused) {
  FastDdsOptions options = faultyUdpOptions("igmpc-datagram-fault-bad");
  options.datagram_faults.duplicate = 1.5;
  EXPECT_THROW(const FastDdsTransport transport(options), InvalidArgument);
}

}  // namespace
}  // namespace igmpc::dds
