// SPDX-License-Identifier: Apache-2.0
#pragma once

// Private to igmpc_dds: a Fast DDS transport that delays, duplicates and reorders the datagrams
// a UDP transport receives, for the fault tests (docs/reliability.md).

#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <set>
#include <thread>
#include <utility>
#include <vector>

#include "igmpc/dds/fastdds_options.h"

namespace igmpc::dds {

/// What one DatagramFaultTransport did, shared with whoever made its descriptor: Fast DDS makes
/// the transport itself, from the descriptor, inside the participant.
struct DatagramFaultCounters {
  std::atomic<std::int64_t> received{0};
  std::atomic<std::int64_t> delayed{0};
  std::atomic<std::int64_t> duplicated{0};
  std::atomic<std::int64_t> reordered{0};

  DatagramFaultCounts snapshot() const;
};

/// Describes a DatagramFaultTransport over `low_level` (a UDPv4 descriptor): put it in a
/// participant's user transports.
struct DatagramFaultTransportDescriptor final
    : public eprosima::fastdds::rtps::ChainingTransportDescriptor {
  /// Throws InvalidArgument if `faults` is not valid.
  DatagramFaultTransportDescriptor(
      std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface> low_level,
      const DatagramFaults& faults, std::shared_ptr<DatagramFaultCounters> counters);

  eprosima::fastdds::rtps::TransportInterface* create_transport() const override;

  DatagramFaults faults;
  std::shared_ptr<DatagramFaultCounters> counters;
};

/// Passes sends through untouched and perturbs what it receives: every received datagram is
/// copied and handed, by one worker thread, to the receiver above at its due time (arrival +
/// delay_ms), twice with probability `duplicate`; with probability `reorder` it is held back
/// until the next datagram from the same sender has been delivered (or, if none comes, until
/// arrival + max(delay_ms, 10 ms)). Perturbing on receipt keeps Fast DDS's send resources out of
/// it. The worker is the only thread that calls a receiver, so no receiver runs twice at once;
/// it never calls one whose input channel was closed (Fast DDS closes a channel before it
/// destroys its receiver).
class DatagramFaultTransport final : public eprosima::fastdds::rtps::ChainingTransport {
 public:
  explicit DatagramFaultTransport(const DatagramFaultTransportDescriptor& descriptor);
  DatagramFaultTransport(const DatagramFaultTransport&) = delete;
  DatagramFaultTransport& operator=(const DatagramFaultTransport&) = delete;
  /// Destroys the UDP transport below (which joins its receive threads), then stops and joins
  /// the worker; datagrams still queued are dropped.
  ~DatagramFaultTransport() override;

  eprosima::fastdds::rtps::TransportDescriptorInterface* get_configuration() override;

  bool OpenInputChannel(const eprosima::fastrtps::rtps::Locator_t& locator,
                        eprosima::fastdds::rtps::TransportReceiverInterface* receiver,
                        std::uint32_t max_message_size) override;
  /// Closes the channel below, then forgets what is queued for its receiver and waits until the
  /// worker is not delivering to it.
  bool CloseInputChannel(const eprosima::fastrtps::rtps::Locator_t& locator) override;
  void shutdown() override;

  bool send(eprosima::fastrtps::rtps::SenderResource* low_sender_resource,
            const eprosima::fastrtps::rtps::octet* send_buffer, std::uint32_t send_buffer_size,
            eprosima::fastrtps::rtps::LocatorsIterator* destination_locators_begin,
            eprosima::fastrtps::rtps::LocatorsIterator* destination_locators_end,
            const std::chrono::steady_clock::time_point& timeout) override;

  void receive(eprosima::fastdds::rtps::TransportReceiverInterface* next_receiver,
               const eprosima::fastrtps::rtps::octet* receive_buffer,
               std::uint32_t receive_buffer_size,
               const eprosima::fastrtps::rtps::Locator_t& local_locator,
               const eprosima::fastrtps::rtps::Locator_t& remote_locator) override;

 private:
  using Clock = std::chrono::steady_clock;
  using Receiver = eprosima::fastdds::rtps::TransportReceiverInterface;
  /// Whose datagrams are reordered among themselves: one receiver, one sender.
  using Stream = std::pair<Receiver*, eprosima::fastrtps::rtps::Locator_t>;

  struct Datagram {
    Receiver* receiver = nullptr;
    std::vector<eprosima::fastrtps::rtps::octet> bytes;
    eprosima::fastrtps::rtps::Locator_t local;
    eprosima::fastrtps::rtps::Locator_t remote;
    int copies = 1;
    bool held = false;       ///< Held back, waiting for a later datagram of its stream.
    bool reordered = false;  ///< Released behind a later datagram of its stream.
  };
  /// Due time -> datagram; equal due times keep their insertion order.
  using Queue = std::multimap<Clock::time_point, Datagram>;

  void deliverDueDatagrams();

  DatagramFaultTransportDescriptor descriptor_;
  const std::chrono::milliseconds delay_;
  const std::chrono::milliseconds hold_;
  std::shared_ptr<DatagramFaultCounters> counters_;

  std::mutex mutex_;
  std::condition_variable queued_;     ///< Something was queued, or stop.
  std::condition_variable delivered_;  ///< The worker finished a delivery.
  std::mt19937_64 random_;
  std::bernoulli_distribution duplicate_;
  std::bernoulli_distribution reorder_;
  Queue queue_;
  std::map<Stream, Queue::iterator> held_;  ///< The held-back datagram of each stream.
  std::map<eprosima::fastrtps::rtps::Locator_t, Receiver*> receivers_;  ///< By input locator.
  std::set<Receiver*> closed_;
  Receiver* delivering_to_ = nullptr;
  bool stop_ = false;
  std::thread worker_;
};

}  // namespace igmpc::dds
