#pragma once

#include <memory>
#include <string>
#include <vector>

#include "igmpc/core/ids.h"

#include "igmpc/dds/transport.h"

namespace igmpc::dds {

/// How a process joins the mission's DDS domain.
struct FastDdsOptions {
  /// DDS domain id in [0, 232]; launch-local.sh picks one per launch so runs do not cross-talk.
  int domain_id = 0;
  /// XML QoS profiles. Empty: the file named by FASTRTPS_DEFAULT_PROFILES_FILE if that is set,
  /// else the copy of deploy/fastdds_profiles.xml built into the binary.
  std::string profiles_file;
  /// Participant profile: "igmpc_participant" (shared memory and UDP) or
  /// "igmpc_participant_udp" (UDPv4 only: across network namespaces or hosts).
  std::string participant_profile = "igmpc_participant";
  /// Shown by discovery tools (for example "igmpc-agent-0").
  std::string participant_name = "igmpc";

  /// DDS-Security (docs/security.md): the folder deploy/security/make-test-pki.sh wrote. Empty:
  /// security off. Set: PKI-DH authentication, permissions access control and AES-GCM-GMAC
  /// encryption with the CA certificates, governance and this identity's files in it.
  std::string security_dir;
  /// Whose certificate, key and permissions in `security_dir`: "simulator", "coordinator" or
  /// "agent-<id>".
  std::string security_identity;
  /// The partition this participant's writers publish in. Empty: the default partition, one
  /// reader per topic. Set (secured missions, publisher_partition.h): a reader per partition
  /// whose writers may publish the topic, each dropping samples that name another publisher.
  std::string partition;
  /// The mission's robots, whose partitions the readers subscribe to when `partition` is set.
  std::vector<RobotId> robots;

  /// Empty if valid, else the first bad field and why.
  std::string validate() const;
};

/// Transport over Fast DDS 2.9: one participant, one writer per advertised topic and one reader
/// per subscription, each with the QoS profile named after its topic. Samples that fail the wire
/// checks are dropped and counted; a handler's exception is caught and counted; Fast DDS's own
/// log goes to igmpc::log(). No Fast DDS type appears in this header.
class FastDdsTransport final : public Transport {
 public:
  /// Throws std::runtime_error if the profiles cannot be loaded or the participant not created.
  explicit FastDdsTransport(const FastDdsOptions& options);
  ~FastDdsTransport() override;

  void advertise(Topic topic) override;
  /// Throws std::runtime_error if the middleware refuses the write.
  void publish(const Sample& sample) override;
  SubscriptionId subscribe(Topic topic, SampleHandler handler) override;
  void unsubscribe(SubscriptionId subscription) override;
  bool flush(std::chrono::milliseconds timeout) override;
  const DropCounters& drops() const override;

  /// Readers currently matched by the writer of `topic` (0 if it has none).
  int matchedReaders(Topic topic) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace igmpc::dds
