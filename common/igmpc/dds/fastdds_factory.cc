#include "igmpc/dds/fastdds_factory.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/log/Log.hpp>

#include <memory>
#include <mutex>
#include <stdexcept>

#include "igmpc/dds/default_profiles.h"
#include "igmpc/logging.h"

namespace igmpc::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

// Routes Fast DDS's own log (stdout by default) to igmpc::log().
class LogForwarder final : public fdds::LogConsumer {
 public:
  void Consume(const fdds::Log::Entry& entry) override {
    const char* category = entry.context.category == nullptr ? "" : entry.context.category;
    switch (entry.kind) {
      case fdds::Log::Error:
        log()->error("fastdds [{}] {}", category, entry.message);
        break;
      case fdds::Log::Warning:
        log()->warn("fastdds [{}] {}", category, entry.message);
        break;
      case fdds::Log::Info:
        log()->debug("fastdds [{}] {}", category, entry.message);
        break;
    }
  }
};

}  // namespace

void prepareFastDdsFactory(const std::string& profiles_file) {
  static std::mutex mutex;
  static bool prepared = false;
  static std::string loaded_file;
  const std::lock_guard lock(mutex);
  if (prepared) {
    if (profiles_file != loaded_file) {
      throw std::runtime_error("FastDdsTransport: profiles '" + loaded_file +
                               "' already loaded in this process; cannot switch to '" +
                               profiles_file + "'");
    }
    return;
  }
  fdds::Log::ClearConsumers();
  fdds::Log::RegisterConsumer(std::make_unique<LogForwarder>());
  fdds::Log::SetVerbosity(fdds::Log::Warning);
  fdds::DomainParticipantFactory* factory = fdds::DomainParticipantFactory::get_instance();
  if (!profiles_file.empty()) {
    if (factory->load_XML_profiles_file(profiles_file) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("FastDdsTransport: cannot load QoS profiles from '" + profiles_file +
                               "'");
    }
  } else {
    // DEFAULT_FASTRTPS_PROFILES.xml in the working directory and FASTRTPS_DEFAULT_PROFILES_FILE.
    factory->load_profiles();
    fdds::DomainParticipantQos probe;
    if (factory->get_participant_qos_from_profile("igmpc_participant", probe) !=
        ReturnCode_t::RETCODE_OK) {
      const std::string_view xml = defaultProfilesXml();
      if (factory->load_XML_profiles_string(xml.data(), xml.size()) != ReturnCode_t::RETCODE_OK) {
        throw std::runtime_error("FastDdsTransport: the built-in QoS profiles do not load");
      }
    }
  }
  prepared = true;
  loaded_file = profiles_file;
}

}  // namespace igmpc::dds
