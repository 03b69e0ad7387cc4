// SPDX-License-Identifier: Apache-2.0
#include "igmpc/dds/fastdds_transport.h"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <shared_mutex>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "igmpc/core/error.h"
#include "igmpc/dds/datagram_fault_transport.h"
#include "igmpc/dds/fastdds_factory.h"
#include "igmpc/dds/msg_conversions.h"
#include "igmpc/dds/robot_content_filter.h"
#include "igmpc/dds/wire_types.h"
#include "igmpc/logging.h"
#include "igmpc/report/text_escaping.h"
#include "igmpc/runtime/invalid_sample.h"
#include "igmpc/runtime/publisher_partition.h"
#include "igmpcPubSubTypes.h"

namespace igmpc::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

// How often the stall watch wakes: any longer gap is a stall of the whole process.
constexpr auto kStallPoll = std::chrono::milliseconds(250);

// Writes `value` (a sample of `topic`) with `writer`, stamped with the tag of its mission;
// throws if the middleware refuses it.
template <typename SampleType>
void writeSample(fdds::DataWriter* writer, runtime::Topic topic, const SampleType& value,
                 std::uint64_t mission) {
  typename Wire<SampleType>::Message message = toMsg(value);
  message.mission(mission);
  if (!writer->write(&message)) {
    throw std::runtime_error("FastDdsTransport: write refused on " +
                             std::string(runtime::topicName(topic)));
  }
}

// A subscription's listener; disable() ends it (the reader itself lives until the transport
// goes, so no callback can race with its deletion). The listeners of one subscription's readers
// (one per partition) share `handler_mutex`, so its handler never runs twice at once.
class SubscriptionListener : public fdds::DataReaderListener {
 public:
  SubscriptionListener(std::shared_ptr<std::mutex> handler_mutex, std::string partition,
                       runtime::SampleFilter filter)
      : handler_mutex_(std::move(handler_mutex)),
        partition_(std::move(partition)),
        filter_(filter) {}

  /// The partition its reader subscribes to; empty: the default one.
  const std::string& partition() const { return partition_; }
  /// Which samples its reader takes (a robot's: through a content-filtered topic).
  const runtime::SampleFilter& filter() const { return filter_; }

  /// When this returns the handler is not running and never runs again.
  void disable() {
    const std::lock_guard lock(*handler_mutex_);
    enabled_ = false;
  }

 protected:
  std::shared_ptr<std::mutex> handler_mutex_;
  std::string partition_;
  runtime::SampleFilter filter_;
  bool enabled_ = true;
};

// Counts and logs a sample the wire checks refused, one from a partition whose publisher may
// not send it, or a handler's exception.
template <typename Message, typename SampleType>
class ReaderListener final : public SubscriptionListener {
 public:
  /// `partition`: the partition this reader subscribes to; empty: the default one, unchecked.
  /// `mission`: the tag of this process's mission; samples of any other are dropped.
  ReaderListener(runtime::Topic topic, runtime::SampleHandler handler, runtime::DropCounters* drops,
                 std::string partition, std::shared_ptr<std::mutex> handler_mutex,
                 std::uint64_t mission, runtime::SampleFilter filter)
      : SubscriptionListener(std::move(handler_mutex), std::move(partition), filter),
        topic_(topic),
        handler_(std::move(handler)),
        drops_(drops),
        mission_(mission) {}

  void on_data_available(fdds::DataReader* reader) override {
    try {
      Message message;
      fdds::SampleInfo info;
      while (reader->take_next_sample(&message, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        deliver(message);
      }
    } catch (const std::exception& error) {
      log()->error("{} reader: {}", runtime::topicShortName(topic_), error.what());
    } catch (...) {
      log()->error("{} reader: a non-standard exception", runtime::topicShortName(topic_));
    }
  }

  void on_requested_incompatible_qos(fdds::DataReader*,
                                     const fdds::RequestedIncompatibleQosStatus& status) override {
    log()->warn("{} reader: a writer offers incompatible QoS (policy id {})",
                runtime::topicShortName(topic_), static_cast<int>(status.last_policy_id));
  }

  void on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& status) override {
    log()->warn("{} reader: {} samples lost in total", runtime::topicShortName(topic_),
                status.total_count);
  }

 private:
  void deliver(const Message& message) {
    const std::lock_guard lock(*handler_mutex_);
    if (!enabled_) return;
    if (message.mission() != mission_) {
      dropForeign(message);
      return;
    }
    SampleType sample;
    try {
      sample = fromMsg(message);
    } catch (const runtime::InvalidSample& invalid) {
      drops_->record(topic_, invalid.reason());
      log()->warn("dropped a {} sample ({}): {}", runtime::topicShortName(topic_),
                  runtime::dropReasonName(invalid.reason()), invalid.what());
      return;
    }
    runtime::Sample received(std::move(sample));
    // A writer that does not know the robot filter sends everything; Fast DDS then filters at
    // the reader, but check anyway.
    if (!filter_.accepts(received)) return;
    if (!partition_.empty()) {
      if (const std::string publisher = runtime::publisherPartition(received);
          publisher != partition_) {
        drops_->record(topic_, runtime::DropReason::kWrongPublisher);
        log()->warn("dropped a {} sample (wrong_publisher): it names {} but came from {}",
                    runtime::topicShortName(topic_), publisher, partition_);
        return;
      }
    }
    try {
      handler_(std::move(received));
    } catch (const std::exception& error) {
      drops_->record(topic_, runtime::DropReason::kHandlerError);
      log()->error("{} handler threw: {}", runtime::topicShortName(topic_), error.what());
    } catch (...) {
      drops_->record(topic_, runtime::DropReason::kHandlerError);
      log()->error("{} handler threw a non-standard exception", runtime::topicShortName(topic_));
    }
  }

  // Another mission shares the domain: its samples are counted, never delivered. Each foreign
  // mission is named once (by its heartbeats, which carry its scenario's name).
  void dropForeign(const Message& message) {
    drops_->record(topic_, runtime::DropReason::kForeignMission);
    if (!foreign_missions_.insert(message.mission()).second) return;
    if constexpr (std::is_same_v<Message, msg::Heartbeat>) {
      log()->warn(
          "another mission shares this DDS domain (scenario '{}', mission tag {:016x}; this "
          "mission's is {:016x}): its samples are dropped and counted as foreign_mission. Give "
          "each mission its own --domain",
          report::escapeForTerminal(message.scenario().to_string()), message.mission(), mission_);
    } else {
      log()->debug("dropped a {} sample of another mission (tag {:016x})",
                   runtime::topicShortName(topic_), message.mission());
    }
  }

  runtime::Topic topic_;
  runtime::SampleHandler handler_;
  runtime::DropCounters* drops_;
  std::uint64_t mission_;
  std::set<std::uint64_t> foreign_missions_;  // named in the log already
};

class WriterListener final : public fdds::DataWriterListener {
 public:
  explicit WriterListener(runtime::Topic topic) : topic_(topic) {}
  void on_offered_incompatible_qos(fdds::DataWriter*,
                                   const fdds::OfferedIncompatibleQosStatus& status) override {
    log()->warn("{} writer: a reader requests incompatible QoS (policy id {})",
                runtime::topicShortName(topic_), static_cast<int>(status.last_policy_id));
  }

 private:
  runtime::Topic topic_;
};

// Remote participants coming and going. A dropped one went silent for longer than its DDS
// lease (hung, partitioned or killed): the middleware removed it and its endpoints, and it must
// be discovered again if it comes back. One that left (deleted its participant) is only logged.
class ParticipantDiscoveryListener final : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(
      fdds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    const std::string name = info.info.m_participantName.to_string();
    switch (info.status) {
      case Status::DISCOVERED_PARTICIPANT:
        log()->debug("fastdds: discovered participant '{}'", name);
        break;
      case Status::REMOVED_PARTICIPANT:
        log()->debug("fastdds: participant '{}' left", name);
        break;
      case Status::DROPPED_PARTICIPANT:
        dropped_.fetch_add(1);
        log()->warn("fastdds: participant '{}' dropped: silent past its lease", name);
        break;
      default:
        break;
    }
  }

  std::int64_t dropped() const { return dropped_.load(); }

 private:
  std::atomic<std::int64_t> dropped_{0};
};

}  // namespace

struct FastDdsTransport::Impl {
  struct TopicEntities {
    fdds::TypeSupport type;
    fdds::Topic* topic = nullptr;
    fdds::DataWriter* writer = nullptr;
    std::unique_ptr<WriterListener> writer_listener;
    std::vector<std::pair<fdds::Subscriber*, fdds::DataReader*>> readers;
    std::vector<std::unique_ptr<SubscriptionListener>> reader_listeners;
    // The content-filtered topics of `topic` in this participant, by robot.
    std::map<int, fdds::ContentFilteredTopic*> robot_filtered;
  };

  fdds::DomainParticipant* participant = nullptr;
  fdds::Publisher* publisher = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  std::string partition;
  std::vector<RobotId> robots;
  // With partitions: one subscriber per writer partition, made on first use.
  std::map<std::string, fdds::Subscriber*> partition_subscribers;
  std::array<TopicEntities, runtime::kTopicCount> topics;
  std::map<runtime::SubscriptionId, std::vector<SubscriptionListener*>> subscriptions;
  runtime::SubscriptionId next_subscription = 1;
  mutable std::mutex mutex;
  // Shared while a writer is used outside `mutex` (publish, flush); exclusive while rejoin()
  // replaces the participant and every entity in it.
  mutable std::shared_mutex participant_mutex;
  int domain_id = 0;
  fdds::DomainParticipantQos qos;
  bool secure = false;
  std::string security_dir;       // With security: the folder of the PKI,
  std::string security_identity;  // and the identity whose files this process uses.
  runtime::DropCounters drops;
  // Outlives every participant: leave() deletes them first.
  ParticipantDiscoveryListener discovery;
  // Set when options.datagram_faults are on.
  std::shared_ptr<DatagramFaultCounters> datagram_faults;
  // Topics whose writers are transient local and keep all (their QoS profiles): a late joiner
  // reads everything ever written, so a rejoin writes it again. Guarded by `mutex`.
  std::array<bool, runtime::kTopicCount> keeps_history{};
  std::vector<runtime::Sample> durable_history;
  std::uint64_t mission = 0;  // FastDdsOptions::mission
  std::int64_t republished = 0;
  std::atomic<std::int64_t> stall_rejoins{0};
  // Wakes every kStallPoll; a longer gap means the whole process was stalled.
  std::thread stall_watch;
  std::mutex stall_watch_mutex;
  std::condition_variable stall_watch_stop;
  bool stopping = false;

  // The topic of `topic`, created with its type on first use. Caller holds `mutex`.
  template <typename SampleType>
  TopicEntities& entities(runtime::Topic topic) {
    TopicEntities& entry = topics[static_cast<int>(topic)];
    if (entry.topic != nullptr) return entry;
    entry.type = fdds::TypeSupport(new typename Wire<SampleType>::PubSubType());
    if (entry.type.register_type(participant) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("FastDdsTransport: cannot register the type of " +
                               std::string(runtime::topicName(topic)));
    }
    entry.topic = participant->create_topic(std::string(runtime::topicName(topic)),
                                            entry.type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (entry.topic == nullptr) {
      throw std::runtime_error("FastDdsTransport: cannot create topic " +
                               std::string(runtime::topicName(topic)));
    }
    return entry;
  }

  template <typename SampleType>
  fdds::DataWriter* writer(runtime::Topic topic) {
    TopicEntities& entry = entities<SampleType>(topic);
    if (entry.writer != nullptr) return entry.writer;
    entry.writer_listener = std::make_unique<WriterListener>(topic);
    entry.writer = publisher->create_datawriter_with_profile(
        entry.topic, std::string(runtime::topicName(topic)), entry.writer_listener.get(),
        fdds::StatusMask::offered_incompatible_qos());
    if (entry.writer == nullptr) {
      fdds::DataWriterQos probe;
      const bool has_profile =
          publisher->get_datawriter_qos_from_profile(std::string(runtime::topicName(topic)),
                                                     probe) == ReturnCode_t::RETCODE_OK;
      throw std::runtime_error("FastDdsTransport: no writer for " +
                               std::string(runtime::topicName(topic)) +
                               (partition.empty() ? "" : " in partition " + partition) + ": " +
                               refusal("data_writer", has_profile, "publish"));
    }
    const fdds::DataWriterQos qos = entry.writer->get_qos();
    keeps_history[static_cast<int>(topic)] =
        qos.durability().kind != fdds::VOLATILE_DURABILITY_QOS &&
        qos.history().kind == fdds::KEEP_ALL_HISTORY_QOS;
    return entry.writer;
  }

  // The subscriber of `writer_partition` (empty: the default one). Caller holds `mutex`.
  fdds::Subscriber* subscriberFor(const std::string& writer_partition) {
    if (writer_partition.empty()) return subscriber;
    fdds::Subscriber*& found = partition_subscribers[writer_partition];
    if (found != nullptr) return found;
    fdds::SubscriberQos qos = fdds::SUBSCRIBER_QOS_DEFAULT;
    qos.partition().push_back(writer_partition.c_str());
    found = participant->create_subscriber(qos);
    if (found == nullptr) {
      throw std::runtime_error("FastDdsTransport: cannot create a subscriber in partition " +
                               writer_partition);
    }
    return found;
  }

  // What a reader with `filter` reads: the topic, or its content-filtered topic of one robot
  // ("robot = <id>", kRobotFilterClass: the first member of every such wire type), made on first
  // use. Caller holds `mutex`.
  fdds::TopicDescription* readable(TopicEntities& entry, runtime::Topic topic,
                                   const runtime::SampleFilter& filter) {
    if (filter.acceptsEverything()) return entry.topic;
    fdds::ContentFilteredTopic*& found = entry.robot_filtered[filter.robot->value];
    if (found != nullptr) return found;
    const std::string robot = std::to_string(filter.robot->value);
    found = participant->create_contentfilteredtopic(
        std::string(runtime::topicName(topic)) + "/robot-" + robot, entry.topic, "robot = %0",
        {robot}, kRobotFilterClass);
    if (found == nullptr) {
      throw std::runtime_error("FastDdsTransport: cannot filter " +
                               std::string(runtime::topicName(topic)) + " on robot " + robot);
    }
    return found;
  }

  // A reader of `topic` for `listener`, in the listener's partition and through its filter.
  // Caller holds `mutex`.
  template <typename SampleType>
  void createReader(runtime::Topic topic, SubscriptionListener* listener) {
    TopicEntities& entry = entities<SampleType>(topic);
    fdds::Subscriber* in = subscriberFor(listener->partition());
    fdds::DataReader* reader = in->create_datareader_with_profile(
        readable(entry, topic, listener->filter()), std::string(runtime::topicName(topic)),
        listener,
        fdds::StatusMask::data_available()
            << fdds::StatusMask::requested_incompatible_qos() << fdds::StatusMask::sample_lost());
    if (reader == nullptr) {
      fdds::DataReaderQos probe;
      const bool has_profile =
          in->get_datareader_qos_from_profile(std::string(runtime::topicName(topic)), probe) ==
          ReturnCode_t::RETCODE_OK;
      throw std::runtime_error(
          "FastDdsTransport: no reader for " + std::string(runtime::topicName(topic)) +
          (listener->partition().empty() ? "" : " in partition " + listener->partition()) + ": " +
          refusal("data_reader", has_profile, "subscribe to"));
    }
    entry.readers.emplace_back(in, reader);
  }

  // Why Fast DDS refused to create a `kind` ("data_writer") entity whose profile exists or not:
  // a missing profile, or (with security) the permissions; never one reported as the other.
  std::string refusal(const std::string& kind, bool has_profile, const std::string& verb) const {
    if (!has_profile) return "no " + kind + " profile of that name in the QoS profiles";
    if (secure) {
      return "refused by DDS-Security access control: the permissions of identity '" +
             security_identity + "' (" + security_dir + "/permissions-" + security_identity +
             ".p7s) do not allow it to " + verb + " this topic there";
    }
    return "Fast DDS refused it (see its error above)";
  }

  // The participant, its publisher and its default subscriber. Caller holds `mutex`.
  void join() {
    fdds::DomainParticipantFactory* factory = fdds::DomainParticipantFactory::get_instance();
    // No status of the entities reaches `discovery`: they have listeners of their own.
    participant = factory->create_participant(domain_id, qos, &discovery, fdds::StatusMask::none());
    if (participant == nullptr) {
      throw std::runtime_error("FastDdsTransport: cannot create a participant in domain " +
                               std::to_string(domain_id) +
                               (secure ? " (security on: see the fastdds errors above)" : ""));
    }
    // Every participant knows the robot filter, so writers evaluate it for their readers.
    if (participant->register_content_filter_factory(kRobotFilterClass,
                                                     &RobotContentFilterFactory::instance()) !=
        ReturnCode_t::RETCODE_OK) {
      factory->delete_participant(participant);
      participant = nullptr;
      throw std::runtime_error("FastDdsTransport: cannot register the robot content filter");
    }
    fdds::PublisherQos publisher_qos = fdds::PUBLISHER_QOS_DEFAULT;
    if (!partition.empty()) publisher_qos.partition().push_back(partition.c_str());
    publisher = participant->create_publisher(publisher_qos);
    subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    if (publisher == nullptr || subscriber == nullptr) {
      factory->delete_participant(participant);
      participant = nullptr;
      throw std::runtime_error("FastDdsTransport: cannot create the publisher and subscriber");
    }
  }

  // Deletes every reader, so no listener runs any more. Caller holds `mutex` (and
  // `participant_mutex` exclusively).
  void deleteReaders() {
    for (TopicEntities& entry : topics) {
      for (const auto& [in, reader] : entry.readers) {
        reader->set_listener(nullptr);
        in->delete_datareader(reader);
      }
      entry.readers.clear();
    }
  }

  // A participant detached from the transport, with its writers' listeners, to be deleted.
  struct Detached {
    fdds::DomainParticipant* participant = nullptr;
    std::vector<std::unique_ptr<WriterListener>> writer_listeners;
  };

  // Forgets the participant and its entities (deleteReaders() first) without deleting them, so
  // that the next join() makes new ones while the old participant still holds its ports. Caller
  // holds `mutex` (and `participant_mutex` exclusively).
  Detached detach() {
    Detached old{participant, {}};
    for (TopicEntities& entry : topics) {
      if (entry.writer != nullptr) entry.writer->set_listener(nullptr);
      if (entry.writer_listener != nullptr) {
        old.writer_listeners.push_back(std::move(entry.writer_listener));
      }
      entry.topic = nullptr;
      entry.writer = nullptr;
      entry.robot_filtered.clear();
    }
    participant = nullptr;
    publisher = nullptr;
    subscriber = nullptr;
    partition_subscribers.clear();
    return old;
  }

  static void destroy(Detached old) {
    old.participant->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(old.participant);
  }

  // Deletes every entity and the participant; the reader listeners stay. Caller holds `mutex`
  // (and `participant_mutex` exclusively).
  void leave() {
    deleteReaders();
    destroy(detach());
  }
};

FastDdsTransport::FastDdsTransport(const FastDdsOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (const std::string error = options.validate(); !error.empty()) {
    throw InvalidArgument("FastDdsOptions: " + error);
  }
  prepareFastDdsFactory(options.profiles_file);
  fdds::DomainParticipantFactory* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options.participant_profile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("FastDdsTransport: no participant profile '" +
                             options.participant_profile + "' in the QoS profiles");
  }
  qos.name(options.participant_name);
  applySecurity(options, qos);
  impl_->datagram_faults = applyDatagramFaults(options, qos);
  impl_->qos = qos;
  impl_->domain_id = options.domain_id;
  impl_->secure = !options.security_dir.empty();
  impl_->security_dir = options.security_dir;
  impl_->security_identity = options.security_identity;
  impl_->partition = options.partition;
  impl_->robots = options.robots;
  impl_->mission = options.mission;
  {
    const std::lock_guard lock(impl_->mutex);
    impl_->join();
  }
  const eprosima::fastrtps::Duration_t& lease =
      qos.wire_protocol().builtin.discovery_config.leaseDuration;
  if (lease != eprosima::fastrtps::c_TimeInfinite) {
    impl_->stall_watch = std::thread(
        [this, limit = std::chrono::nanoseconds(lease.to_ns())] { watchForStalls(limit); });
  }
}

FastDdsTransport::~FastDdsTransport() {
  {
    const std::lock_guard lock(impl_->stall_watch_mutex);
    impl_->stopping = true;
  }
  impl_->stall_watch_stop.notify_all();
  if (impl_->stall_watch.joinable()) impl_->stall_watch.join();
  const std::unique_lock participant_lock(impl_->participant_mutex);
  const std::lock_guard lock(impl_->mutex);
  impl_->leave();
  if (impl_->datagram_faults != nullptr) {
    // Final: the participant's transports are gone.
    const DatagramFaultCounts counts = impl_->datagram_faults->snapshot();
    log()->info("datagram faults: {} received, {} delayed, {} duplicated, {} reordered",
                counts.received, counts.delayed, counts.duplicated, counts.reordered);
  }
}

void FastDdsTransport::advertise(runtime::Topic topic) {
  const std::lock_guard lock(impl_->mutex);
  const auto start = std::chrono::steady_clock::now();
  withSampleType(topic, [&](auto type) {
    using SampleType = typename decltype(type)::type;
    impl_->writer<SampleType>(topic);
  });
  log()->debug(
      "fastdds: writer of {} ready in {:.1f} ms", runtime::topicName(topic),
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
}

void FastDdsTransport::publish(const runtime::Sample& sample) {
  const runtime::Topic topic = runtime::topicOf(sample);
  std::visit(
      [&](const auto& value) {
        using SampleType = std::decay_t<decltype(value)>;
        const std::shared_lock participant_lock(impl_->participant_mutex);
        fdds::DataWriter* writer = nullptr;
        {
          const std::lock_guard lock(impl_->mutex);
          writer = impl_->writer<SampleType>(topic);
        }
        writeSample(writer, topic, value, impl_->mission);
        const std::lock_guard lock(impl_->mutex);
        if (impl_->keeps_history[static_cast<int>(topic)]) impl_->durable_history.push_back(sample);
      },
      sample);
}

runtime::SubscriptionId FastDdsTransport::subscribe(runtime::Topic topic,
                                                    runtime::SampleHandler handler) {
  return subscribe(topic, runtime::SampleFilter{}, std::move(handler));
}

runtime::SubscriptionId FastDdsTransport::subscribe(runtime::Topic topic,
                                                    const runtime::SampleFilter& filter,
                                                    runtime::SampleHandler handler) {
  checkFilter(topic, filter);
  const std::lock_guard lock(impl_->mutex);
  const runtime::SubscriptionId id = impl_->next_subscription++;
  withSampleType(topic, [&](auto type) {
    using SampleType = typename decltype(type)::type;
    using Message = typename Wire<SampleType>::Message;
    Impl::TopicEntities& entry = impl_->entities<SampleType>(topic);
    // Without partitions one reader in the default partition; with them one per partition whose
    // writers may publish the topic, so each knows who its samples come from.
    const std::vector<std::string> partitions =
        impl_->partition.empty() ? std::vector<std::string>{""}
                                 : runtime::writerPartitions(topic, impl_->robots);
    std::vector<SubscriptionListener*>& listeners = impl_->subscriptions[id];
    const auto handler_mutex = std::make_shared<std::mutex>();
    for (const std::string& partition : partitions) {
      auto listener = std::make_unique<ReaderListener<Message, SampleType>>(
          topic, handler, &impl_->drops, partition, handler_mutex, impl_->mission, filter);
      impl_->createReader<SampleType>(topic, listener.get());
      listeners.push_back(listener.get());
      entry.reader_listeners.push_back(std::move(listener));
    }
    const fdds::DataReaderQos qos = entry.readers.back().second->get_qos();
    log()->debug(
        "fastdds: reader of {}: {}, {}, {} {}", runtime::topicName(topic),
        qos.reliability().kind == fdds::RELIABLE_RELIABILITY_QOS ? "reliable" : "best effort",
        qos.durability().kind == fdds::TRANSIENT_LOCAL_DURABILITY_QOS ? "transient local"
                                                                      : "volatile",
        qos.history().kind == fdds::KEEP_ALL_HISTORY_QOS ? "keep all" : "keep last",
        qos.history().depth);
  });
  log()->debug("fastdds: reader of {} ready", runtime::topicName(topic));
  return id;
}

void FastDdsTransport::unsubscribe(runtime::SubscriptionId subscription) {
  std::vector<SubscriptionListener*> listeners;
  {
    const std::lock_guard lock(impl_->mutex);
    const auto found = impl_->subscriptions.find(subscription);
    if (found == impl_->subscriptions.end()) return;
    listeners = std::move(found->second);
    impl_->subscriptions.erase(found);
  }
  for (SubscriptionListener* listener : listeners) listener->disable();
}

bool FastDdsTransport::flush(std::chrono::milliseconds timeout) {
  const std::shared_lock participant_lock(impl_->participant_mutex);
  std::vector<fdds::DataWriter*> writers;
  {
    const std::lock_guard lock(impl_->mutex);
    for (const Impl::TopicEntities& entry : impl_->topics) {
      if (entry.writer != nullptr) writers.push_back(entry.writer);
    }
  }
  const auto until = std::chrono::steady_clock::now() + timeout;
  bool acknowledged = true;
  for (fdds::DataWriter* writer : writers) {
    const auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(
        until - std::chrono::steady_clock::now());
    const std::int64_t nanoseconds = std::max<std::int64_t>(0, left.count());
    const eprosima::fastrtps::Duration_t wait(
        static_cast<std::int32_t>(nanoseconds / 1'000'000'000),
        static_cast<std::uint32_t>(nanoseconds % 1'000'000'000));
    if (writer->get_qos().reliability().kind != fdds::RELIABLE_RELIABILITY_QOS) continue;
    acknowledged =
        writer->wait_for_acknowledgments(wait) == ReturnCode_t::RETCODE_OK && acknowledged;
  }
  return acknowledged;
}

void FastDdsTransport::rejoin() {
  const std::unique_lock participant_lock(impl_->participant_mutex);
  const std::lock_guard lock(impl_->mutex);
  std::vector<runtime::Topic> advertised;
  for (int index = 0; index < runtime::kTopicCount; ++index) {
    if (impl_->topics[index].writer != nullptr)
      advertised.push_back(static_cast<runtime::Topic>(index));
  }
  // The new participant is made while the old one still holds its ports, so it gets new ones:
  // after a stall, peers may hold the old shared-memory ports as broken (Fast DDS 2.9.1).
  impl_->deleteReaders();
  Impl::Detached old = impl_->detach();
  impl_->join();
  for (int index = 0; index < runtime::kTopicCount; ++index) {
    const runtime::Topic topic = static_cast<runtime::Topic>(index);
    withSampleType(topic, [&](auto type) {
      using SampleType = typename decltype(type)::type;
      if (std::find(advertised.begin(), advertised.end(), topic) != advertised.end()) {
        impl_->writer<SampleType>(topic);
      }
      for (const std::unique_ptr<SubscriptionListener>& listener :
           impl_->topics[index].reader_listeners) {
        impl_->createReader<SampleType>(topic, listener.get());
      }
    });
  }
  Impl::destroy(std::move(old));
  for (const runtime::Sample& sample : impl_->durable_history) {
    std::visit(
        [&](const auto& value) {
          using SampleType = std::decay_t<decltype(value)>;
          writeSample(impl_->writer<SampleType>(runtime::topicOf(sample)), runtime::topicOf(sample),
                      value, impl_->mission);
        },
        sample);
  }
  impl_->republished += static_cast<std::int64_t>(impl_->durable_history.size());
  log()->info(
      "fastdds: rejoined domain {} as a new participant ({} writers, subscriptions kept, {} "
      "durable samples written again)",
      impl_->domain_id, advertised.size(), impl_->durable_history.size());
}

void FastDdsTransport::watchForStalls(std::chrono::nanoseconds lease) {
  using std::chrono::steady_clock;
  auto last = steady_clock::now();
  std::unique_lock lock(impl_->stall_watch_mutex);
  while (!impl_->stall_watch_stop.wait_for(lock, kStallPoll, [&] { return impl_->stopping; })) {
    const steady_clock::duration gap = steady_clock::now() - last;
    last = steady_clock::now();
    if (gap <= lease) continue;
    lock.unlock();
    log()->warn(
        "fastdds: this process was stalled for {:.1f} s, longer than its participant lease "
        "({:.1f} s): its peers have dropped it; rejoining as a new participant",
        std::chrono::duration<double>(gap).count(), std::chrono::duration<double>(lease).count());
    try {
      rejoin();
      impl_->stall_rejoins.fetch_add(1);
    } catch (const std::exception& error) {
      log()->error("fastdds: the rejoin after a stall failed: {}", error.what());
    }
    last = steady_clock::now();
    lock.lock();
  }
}

const runtime::DropCounters& FastDdsTransport::drops() const { return impl_->drops; }

runtime::DiscoveryCounts FastDdsTransport::discoveryCounts() const {
  const std::lock_guard lock(impl_->mutex);
  return {impl_->discovery.dropped(), impl_->stall_rejoins.load(), impl_->republished};
}

DatagramFaultCounts FastDdsTransport::datagramFaults() const {
  if (impl_->datagram_faults == nullptr) return {};
  return impl_->datagram_faults->snapshot();
}

int FastDdsTransport::matchedReaders(runtime::Topic topic) const {
  const std::lock_guard lock(impl_->mutex);
  const Impl::TopicEntities& entry = impl_->topics[static_cast<int>(topic)];
  if (entry.writer == nullptr) return 0;
  fdds::PublicationMatchedStatus status;
  entry.writer->get_publication_matched_status(status);
  return status.current_count;
}

std::optional<int> FastDdsTransport::matchedWriters(runtime::Topic topic) const {
  const std::lock_guard lock(impl_->mutex);
  const Impl::TopicEntities& entry = impl_->topics[static_cast<int>(topic)];
  if (entry.readers.empty()) return std::nullopt;
  int fewest = std::numeric_limits<int>::max();
  int in_partitions = 0;
  for (const auto& [subscriber, reader] : entry.readers) {
    fdds::SubscriptionMatchedStatus status;
    reader->get_subscription_matched_status(status);
    fewest = std::min(fewest, status.current_count);
    in_partitions += status.current_count;
  }
  return impl_->partition.empty() ? fewest : in_partitions;
}

}  // namespace igmpc::dds
