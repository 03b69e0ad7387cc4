// SPDX-License-Identifier: Apache-2.0
#include "igmpc/dds/fault_injector.h"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <stdexcept>
#include <thread>

#include "igmpc/core/error.h"
#include "igmpc/dds/fastdds_factory.h"
#include "igmpc/dds/msg_conversions.h"
#include "igmpcPubSubTypes.h"

namespace igmpc::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

struct FaultInjector::Impl {
  fdds::DomainParticipant* participant = nullptr;
  fdds::TypeSupport type{new msg::InformationContributionPubSubType()};
  fdds::Publisher* publisher = nullptr;
  fdds::Topic* topic = nullptr;
  fdds::DataWriter* writer = nullptr;
  std::uint64_t mission = 0;  // FastDdsOptions::mission

  void write(msg::InformationContribution& message) {
    message.mission(mission);
    if (!writer->write(&message)) {
      throw std::runtime_error("FaultInjector: write refused");
    }
  }
};

FaultInjector::FaultInjector(const FastDdsOptions& options) : impl_(std::make_unique<Impl>()) {
  if (const std::string error = options.validate(); !error.empty()) {
    throw InvalidArgument("FastDdsOptions: " + error);
  }
  prepareFastDdsFactory(options.profiles_file);
  impl_->mission = options.mission;
  fdds::DomainParticipantFactory* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options.participant_profile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("FaultInjector: no participant profile " +
                             options.participant_profile);
  }
  qos.name(options.participant_name);
  applySecurity(options, qos);
  impl_->participant = factory->create_participant(options.domain_id, qos);
  if (impl_->participant == nullptr) throw std::runtime_error("FaultInjector: no participant");
  try {
    createWriter(options);
  } catch (...) {
    // The participant must go before the type it holds (impl_ goes with this throw).
    impl_->participant->delete_contained_entities();
    factory->delete_participant(impl_->participant);
    throw;
  }
}

void FaultInjector::createWriter(const FastDdsOptions& options) {
  impl_->type.register_type(impl_->participant);
  const std::string name(runtime::topicName(runtime::Topic::kContribution));
  impl_->topic =
      impl_->participant->create_topic(name, impl_->type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::PublisherQos publisher_qos = fdds::PUBLISHER_QOS_DEFAULT;
  if (!options.partition.empty()) publisher_qos.partition().push_back(options.partition.c_str());
  impl_->publisher = impl_->participant->create_publisher(publisher_qos);
  if (impl_->topic == nullptr || impl_->publisher == nullptr) {
    throw std::runtime_error("FaultInjector: cannot create the contribution topic");
  }
  impl_->writer = impl_->publisher->create_datawriter_with_profile(impl_->topic, name);
  if (impl_->writer == nullptr) throw std::runtime_error("FaultInjector: no writer for " + name);
}

FaultInjector::~FaultInjector() {
  impl_->participant->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(impl_->participant);
}

void FaultInjector::publishContribution(const runtime::ContributionSample& sample) {
  msg::InformationContribution message = toMsg(sample);
  impl_->write(message);
}

void FaultInjector::publishContributionWithInformationSize(
    const runtime::ContributionSample& sample, int information_numbers) {
  if (information_numbers < 0 || information_numbers > 9) {
    throw InvalidArgument("FaultInjector: information_numbers must be in [0, 9], got " +
                          std::to_string(information_numbers));
  }
  msg::InformationContribution message = toMsg(sample);
  message.information().resize(static_cast<std::size_t>(information_numbers), 1.0);
  impl_->write(message);
}

bool FaultInjector::waitForReaders(int count, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (true) {
    fdds::PublicationMatchedStatus status;
    impl_->writer->get_publication_matched_status(status);
    if (status.current_count >= count) return true;
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

int FaultInjector::matchedReaders() const {
  fdds::PublicationMatchedStatus status;
  impl_->writer->get_publication_matched_status(status);
  return status.current_count;
}

bool FaultInjector::waitUntilUnmatched(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (matchedReaders() > 0) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

bool FaultInjector::flush(std::chrono::milliseconds timeout) {
  const std::int64_t nanoseconds =
      std::chrono::duration_cast<std::chrono::nanoseconds>(timeout).count();
  const eprosima::fastrtps::Duration_t wait(
      static_cast<std::int32_t>(nanoseconds / 1'000'000'000),
      static_cast<std::uint32_t>(nanoseconds % 1'000'000'000));
  return impl_->writer->wait_for_acknowledgments(wait) == ReturnCode_t::RETCODE_OK;
}

}  // namespace igmpc::dds
