// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "igmpc/core/ids.h"

namespace igmpc::dds {

/// Faults the UDP transport injects into every datagram it receives, for the fault tests
/// (docs/reliability.md): the reliable protocol must repair them. All zero: off.
struct DatagramFaults {
  /// Every datagram is delivered this long after it arrived [ms].
  int delay_ms = 0;
  /// Probability in [0, 1] that a datagram is delivered twice.
  double duplicate = 0.0;
  /// Probability in [0, 1] that a datagram is held back and delivered right after the next one
  /// from the same sender, or, if none comes, at its hold deadline (arrival + max(delay_ms,
  /// 10 ms)): nothing is lost.
  double reorder = 0.0;
  /// Seed of the draws (std::mt19937_64), so that a run's decisions are repeatable.
  std::uint64_t seed = 0;

  /// True if any fault is on.
  bool any() const { return delay_ms > 0 || duplicate > 0.0 || reorder > 0.0; }
  /// Empty if valid, else the first bad field and why.
  std::string validate() const;
};

/// What the datagram faults of one participant did so far.
struct DatagramFaultCounts {
  std::int64_t received = 0;    ///< Datagrams the UDP transport received.
  std::int64_t delayed = 0;     ///< Delivered delay_ms or more after they arrived.
  std::int64_t duplicated = 0;  ///< Second copies delivered.
  std::int64_t reordered = 0;   ///< Delivered after a later datagram of the same sender.
};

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

  /// The tag of this process's mission (mission_identity.h): stamped on every sample written;
  /// received samples with another tag (a second mission on the domain) are dropped and counted
  /// (DropReason::kForeignMission).
  std::uint64_t mission = 0;

  /// Datagram faults (fault tests only). Need participant_profile "igmpc_participant_udp":
  /// shared memory would carry the traffic past them.
  DatagramFaults datagram_faults;

  /// Empty if valid, else the first bad field and why.
  std::string validate() const;
};

}  // namespace igmpc::dds
