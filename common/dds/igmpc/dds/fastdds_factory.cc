// SPDX-License-Identifier: Apache-2.0
#include "igmpc/dds/fastdds_factory.h"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <atomic>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/log/Log.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "igmpc/core/error.h"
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
        if (entry.message.find("segment_size may be insufficient") != std::string::npos) {
          sharedMemoryOverflow(category, entry.message);
        } else if (expected(entry.message)) {
          log()->debug("fastdds [{}] {}", category, entry.message);
        } else {
          log()->warn("fastdds [{}] {}", category, entry.message);
        }
        break;
      case fdds::Log::Info:
        log()->debug("fastdds [{}] {}", category, entry.message);
        break;
    }
  }

 private:
  // Discovery at start-up floods the shared-memory ports of a host for a moment, and Fast DDS
  // warns that a buffer was dropped; the reliable topics repair it (docs/runtime.md, "Known
  // problems"). Said once, as what it is, rather than as a warning in every process's log.
  void sharedMemoryOverflow(const char* category, const std::string& message) {
    if (!shared_memory_overflow_said_.exchange(true)) {
      log()->info(
          "fastdds: a shared-memory buffer overflowed (discovery traffic at start-up; the "
          "reliable topics resend what it dropped, docs/runtime.md)");
    }
    log()->debug("fastdds [{}] {}", category, message);
  }

  std::atomic<bool> shared_memory_overflow_said_{false};

  // Warnings a secured mission produces by design, hundreds of times at start-up: a reader of
  // one robot's partition meeting the writers of the others (publisher_partition.h), and
  // samples that arrive while a peer's crypto handshake is still under way (repaired by the
  // reliable protocol once it completes).
  static bool expected(const std::string& message) {
    return message.find("Different Partitions") != std::string::npos ||
           message.find("No key material yet") != std::string::npos;
  }
};

// Registered with std::atexit after the logger exists, so it runs before the logger is
// destroyed: delivers what Fast DDS has queued, then stops its log thread with no consumer left.
// Without it, Fast DDS's log thread (stopped by a static destructor of its own, which may run
// after the logger's) can forward an entry queued during teardown ("Automatically unmatching on
// ~WriterProxy") to a destroyed logger: a process crashed at exit in
// spdlog::sinks::sink::should_log (docs/reliability.md).
void stopLogForwarding() {
  fdds::Log::Flush();
  fdds::Log::ClearConsumers();
  fdds::Log::KillThread();
}

}  // namespace

void applySecurity(const FastDdsOptions& options, fdds::DomainParticipantQos& qos) {
  if (options.security_dir.empty()) return;
  if (options.security_identity.empty()) {
    throw InvalidArgument("FastDdsOptions: security_identity must be set with security_dir");
  }
  const std::filesystem::path dir = std::filesystem::absolute(options.security_dir);
  const std::string& identity = options.security_identity;
  // Property names of Fast DDS 2.9's builtin plugins (DDS-Security 1.1, section 9).
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  const std::vector<std::pair<std::string, std::string>> files = {
      {auth + "identity_ca", "identity_ca.pem"},
      {auth + "identity_certificate", identity + ".cert.pem"},
      {auth + "private_key", identity + ".key.pem"},
      {access + "permissions_ca", "permissions_ca.pem"},
      {access + "governance", "governance.p7s"},
      {access + "permissions", "permissions-" + identity + ".p7s"},
  };
  auto& properties = qos.properties().properties();
  properties.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  properties.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  properties.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  for (const auto& [name, file] : files) {
    const std::filesystem::path path = dir / file;
    // Say what is wrong with the file: Fast DDS itself reports only that security failed.
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(path, error);
    if (!std::filesystem::exists(status)) {
      throw InvalidArgument("security: " + path.string() +
                            (error && error != std::errc::no_such_file_or_directory
                                 ? ": cannot read: " + error.message()
                                 : std::string(" missing (make it with "
                                               "deploy/security/make-test-pki.sh)")));
    }
    if (!std::filesystem::is_regular_file(status)) {
      throw InvalidArgument("security: " + path.string() + ": not a regular file");
    }
    const int descriptor = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (descriptor < 0) {
      throw InvalidArgument("security: " + path.string() +
                            ": cannot open: " + std::strerror(errno));
    }
    ::close(descriptor);
    properties.emplace_back(name, "file://" + path.string());
  }
}

std::shared_ptr<DatagramFaultCounters> applyDatagramFaults(const FastDdsOptions& options,
                                                           fdds::DomainParticipantQos& qos) {
  if (!options.datagram_faults.any()) return nullptr;
  auto counters = std::make_shared<DatagramFaultCounters>();
  std::vector<std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface>>& transports =
      qos.transport().user_transports;
  bool wrapped = false;
  for (auto& transport : transports) {
    if (std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(transport)) {
      transport = std::make_shared<DatagramFaultTransportDescriptor>(
          transport, options.datagram_faults, counters);
      wrapped = true;
    }
  }
  if (!wrapped) {
    transports.push_back(std::make_shared<DatagramFaultTransportDescriptor>(
        std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(),
        options.datagram_faults, counters));
  }
  qos.transport().use_builtin_transports = false;
  eprosima::fastrtps::LibrarySettingsAttributes library;
  library.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(library);
  return counters;
}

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
  log();  // the logger before the handler, so the logger is destroyed after it runs
  std::atexit(stopLogForwarding);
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
