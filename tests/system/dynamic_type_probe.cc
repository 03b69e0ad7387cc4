// SPDX-License-Identifier: Apache-2.0
// What a generic DDS tool sees of igmpc's topics: a participant built without igmpc's types
// (it links Fast DDS only) learns the type of TOPIC from discovery (the type object every igmpc
// writer announces, fastddsgen -typeobject), subscribes through a dynamic type and prints the
// first sample's members of primitive type, one "name = value" per line.
//
//   igmpc_dynamic_type_probe DOMAIN TOPIC [timeout_seconds=20]
//
// Exit codes: 0 printed a sample, 1 no type or no sample within the timeout, 2 bad arguments.
// Used by GenericTools.AParticipantWithoutOurTypesDecodesOurSamples (adapter_test.cc).

#include <fastrtps/types/DynamicData.h>
#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicPubSubType.h>
#include <fastrtps/types/DynamicType.h>
#include <fastrtps/types/DynamicTypeMember.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <string>
#include <thread>

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace types = eprosima::fastrtps::types;

/// Keeps the dynamic type discovery announces for the topic asked for.
class TypeDiscovery final : public fdds::DomainParticipantListener {
 public:
  explicit TypeDiscovery(std::string topic) : topic_(std::move(topic)) {}

  void on_type_discovery(fdds::DomainParticipant*, const eprosima::fastrtps::rtps::SampleIdentity&,
                         const eprosima::fastrtps::string_255& topic, const types::TypeIdentifier*,
                         const types::TypeObject*, types::DynamicType_ptr type) override {
    if (std::string(topic.c_str()) != topic_ || !type) return;
    const std::lock_guard lock(mutex_);
    type_ = type;
    found_.notify_all();
  }

  types::DynamicType_ptr waitFor(std::chrono::seconds timeout) {
    std::unique_lock lock(mutex_);
    found_.wait_for(lock, timeout, [this] { return static_cast<bool>(type_); });
    return type_;
  }

 private:
  std::string topic_;
  std::mutex mutex_;
  std::condition_variable found_;
  types::DynamicType_ptr type_;
};

void printPrimitives(const types::DynamicType_ptr& type, types::DynamicData& data) {
  std::map<types::MemberId, types::DynamicTypeMember*> members;
  type->get_all_members(members);
  for (const auto& [id, member] : members) {
    const std::string name = member->get_name();
    switch (member->get_descriptor()->get_kind()) {
      case types::TK_INT32:
        std::printf("%s = %d\n", name.c_str(), data.get_int32_value(id));
        break;
      case types::TK_UINT64:
        std::printf("%s = %llu\n", name.c_str(),
                    static_cast<unsigned long long>(data.get_uint64_value(id)));
        break;
      case types::TK_FLOAT64:
        std::printf("%s = %.17g\n", name.c_str(), data.get_float64_value(id));
        break;
      default:
        std::printf("%s = (not a primitive)\n", name.c_str());
        break;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: %s DOMAIN TOPIC [timeout_seconds=20]\n", argv[0]);
    return 2;
  }
  const int domain = std::atoi(argv[1]);
  const std::string topic_name = argv[2];
  const std::chrono::seconds timeout(argc > 3 ? std::atoi(argv[3]) : 20);
  const auto until = std::chrono::steady_clock::now() + timeout;

  TypeDiscovery discovery(topic_name);
  fdds::DomainParticipantQos qos = fdds::PARTICIPANT_QOS_DEFAULT;
  fdds::DomainParticipant* participant =
      fdds::DomainParticipantFactory::get_instance()->create_participant(domain, qos, &discovery);
  if (participant == nullptr) {
    std::fprintf(stderr, "cannot join domain %d\n", domain);
    return 1;
  }
  int status = 1;
  if (types::DynamicType_ptr type = discovery.waitFor(timeout)) {
    fdds::TypeSupport support(new types::DynamicPubSubType(type));
    // Match by the type's name: announcing the type information of the dynamic type, this
    // reader never matched igmpc's writers (Fast DDS 2.9.1, measured); by name it does.
    support->auto_fill_type_information(false);
    support->auto_fill_type_object(false);
    support.register_type(participant);
    fdds::Topic* topic =
        participant->create_topic(topic_name, support.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    fdds::Subscriber* subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    fdds::DataReaderQos reader_qos = fdds::DATAREADER_QOS_DEFAULT;
    reader_qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    fdds::DataReader* reader =
        topic && subscriber ? subscriber->create_datareader(topic, reader_qos) : nullptr;
    types::DynamicData_ptr data(types::DynamicDataFactory::get_instance()->create_data(type));
    if (reader == nullptr)
      std::fprintf(stderr, "cannot create a reader of %s\n", topic_name.c_str());
    while (reader != nullptr && std::chrono::steady_clock::now() < until) {
      fdds::SampleInfo info;
      if (reader->take_next_sample(data.get(), &info) == ReturnCode_t::RETCODE_OK &&
          info.valid_data) {
        std::printf("type = %s\n", support.get_type_name().c_str());
        printPrimitives(type, *data);
        status = 0;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (status != 0)
      std::fprintf(stderr, "no sample of %s within the timeout\n", topic_name.c_str());
  } else {
    std::fprintf(stderr, "no type announced for %s within %lld s\n", topic_name.c_str(),
                 static_cast<long long>(timeout.count()));
  }
  participant->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
  return status;
}
