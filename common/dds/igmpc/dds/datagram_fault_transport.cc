// SPDX-License-Identifier: Apache-2.0
#include "igmpc/dds/datagram_fault_transport.h"

#include <fastdds/rtps/network/SenderResource.h>

#include <algorithm>
#include <exception>
#include <string>
#include <utility>

#include "igmpc/core/error.h"
#include "igmpc/logging.h"

namespace igmpc::dds {
namespace {

namespace rtps = eprosima::fastdds::rtps;
using eprosima::fastrtps::rtps::Locator_t;
using eprosima::fastrtps::rtps::octet;

/// How long a held-back datagram waits for a later one when there is no delay: long enough for
/// the next datagram of a burst, short next to the reliable writers' 100 ms heartbeat period.
constexpr std::chrono::milliseconds kShortestHold{10};

}  // namespace

DatagramFaultCounts DatagramFaultCounters::snapshot() const {
  return {received.load(), delayed.load(), duplicated.load(), reordered.load()};
}

DatagramFaultTransportDescriptor::DatagramFaultTransportDescriptor(
    std::shared_ptr<rtps::TransportDescriptorInterface> low_level, const DatagramFaults& faults,
    std::shared_ptr<DatagramFaultCounters> counters)
    : ChainingTransportDescriptor(std::move(low_level)),
      faults(faults),
      counters(std::move(counters)) {
  if (const std::string error = faults.validate(); !error.empty()) {
    throw InvalidArgument("DatagramFaults: " + error);
  }
}

rtps::TransportInterface* DatagramFaultTransportDescriptor::create_transport() const {
  return new DatagramFaultTransport(*this);
}

DatagramFaultTransport::DatagramFaultTransport(const DatagramFaultTransportDescriptor& descriptor)
    : ChainingTransport(descriptor),
      descriptor_(descriptor),
      delay_(descriptor.faults.delay_ms),
      hold_(std::max(delay_, kShortestHold)),
      counters_(descriptor.counters),
      random_(descriptor.faults.seed),
      duplicate_(descriptor.faults.duplicate),
      reorder_(descriptor.faults.reorder),
      worker_([this] { deliverDueDatagrams(); }) {}

DatagramFaultTransport::~DatagramFaultTransport() {
  // The UDP transport first, while this object is whole: its receive threads call receive()
  // until it has closed its channels (and ChainingTransport's members would otherwise go in the
  // wrong order, the receivers before the threads that call them).
  low_level_transport_.reset();
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  queued_.notify_all();
  worker_.join();
}

rtps::TransportDescriptorInterface* DatagramFaultTransport::get_configuration() {
  return &descriptor_;
}

bool DatagramFaultTransport::OpenInputChannel(const Locator_t& locator, Receiver* receiver,
                                              std::uint32_t max_message_size) {
  {
    const std::lock_guard lock(mutex_);
    // The first receiver of a locator stays, as in ChainingTransport.
    receivers_.emplace(locator, receiver);
    closed_.erase(receiver);
  }
  return ChainingTransport::OpenInputChannel(locator, receiver, max_message_size);
}

bool DatagramFaultTransport::CloseInputChannel(const Locator_t& locator) {
  const bool closed = ChainingTransport::CloseInputChannel(locator);
  std::unique_lock lock(mutex_);
  const auto found = receivers_.find(locator);
  if (found == receivers_.end()) return closed;
  Receiver* receiver = found->second;
  receivers_.erase(found);
  closed_.insert(receiver);
  std::erase_if(queue_, [&](const auto& entry) { return entry.second.receiver == receiver; });
  std::erase_if(held_, [&](const auto& entry) { return entry.first.first == receiver; });
  if (std::this_thread::get_id() != worker_.get_id()) {
    delivered_.wait(lock, [&] { return delivering_to_ != receiver; });
  }
  return closed;
}

void DatagramFaultTransport::shutdown() { low_level_transport_->shutdown(); }

bool DatagramFaultTransport::send(
    eprosima::fastrtps::rtps::SenderResource* low_sender_resource, const octet* send_buffer,
    std::uint32_t send_buffer_size,
    eprosima::fastrtps::rtps::LocatorsIterator* destination_locators_begin,
    eprosima::fastrtps::rtps::LocatorsIterator* destination_locators_end,
    const std::chrono::steady_clock::time_point& timeout) {
  return low_sender_resource->send(send_buffer, send_buffer_size, destination_locators_begin,
                                   destination_locators_end, timeout);
}

void DatagramFaultTransport::receive(Receiver* next_receiver, const octet* receive_buffer,
                                     std::uint32_t receive_buffer_size,
                                     const Locator_t& local_locator,
                                     const Locator_t& remote_locator) {
  ++counters_->received;
  const std::lock_guard lock(mutex_);
  if (stop_ || closed_.contains(next_receiver)) return;
  const Clock::time_point now = Clock::now();
  Datagram datagram{next_receiver,
                    {receive_buffer, receive_buffer + receive_buffer_size},
                    local_locator,
                    remote_locator};
  datagram.copies = duplicate_(random_) ? 2 : 1;
  const Clock::time_point due = now + delay_;
  const Stream stream{next_receiver, remote_locator};
  if (const auto held = held_.find(stream); held != held_.end()) {
    // This datagram overtakes the held one, which follows right behind it.
    queue_.emplace(due, std::move(datagram));
    Queue::node_type node = queue_.extract(held->second);
    node.key() = due;
    node.mapped().held = false;
    node.mapped().reordered = true;
    queue_.insert(std::move(node));  // After the equal keys: behind this datagram.
    held_.erase(held);
  } else if (reorder_(random_)) {
    datagram.held = true;
    held_.emplace(stream, queue_.emplace(now + hold_, std::move(datagram)));
  } else {
    queue_.emplace(due, std::move(datagram));
  }
  queued_.notify_one();
}

void DatagramFaultTransport::deliverDueDatagrams() {
  std::unique_lock lock(mutex_);
  while (!stop_) {
    if (queue_.empty()) {
      queued_.wait(lock);
      continue;
    }
    const auto next = queue_.begin();
    if (next->first > Clock::now()) {
      // A copy: CloseInputChannel may erase the node while this waits (AddressSanitizer saw the
      // wait read the freed key).
      const Clock::time_point due = next->first;
      queued_.wait_until(lock, due);
      continue;
    }
    Datagram datagram = std::move(next->second);
    queue_.erase(next);
    // Released at its hold deadline: no later datagram of its stream came.
    if (datagram.held) held_.erase({datagram.receiver, datagram.remote});
    delivering_to_ = datagram.receiver;
    lock.unlock();
    try {
      for (int copy = 0; copy < datagram.copies; ++copy) {
        datagram.receiver->OnDataReceived(datagram.bytes.data(),
                                          static_cast<std::uint32_t>(datagram.bytes.size()),
                                          datagram.local, datagram.remote);
      }
    } catch (const std::exception& error) {
      log()->error("datagram faults: receiver threw: {}", error.what());
    } catch (...) {
      log()->error("datagram faults: receiver threw");
    }
    if (delay_.count() > 0) ++counters_->delayed;
    counters_->duplicated += datagram.copies - 1;
    if (datagram.reordered) ++counters_->reordered;
    lock.lock();
    delivering_to_ = nullptr;
    delivered_.notify_all();
  }
}

}  // namespace igmpc::dds
