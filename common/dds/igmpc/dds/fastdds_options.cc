// SPDX-License-Identifier: Apache-2.0
#include "igmpc/dds/fastdds_options.h"

namespace igmpc::dds {

std::string DatagramFaults::validate() const {
  if (delay_ms < 0) return "delay_ms: must be >= 0, got " + std::to_string(delay_ms);
  if (!(duplicate >= 0.0 && duplicate <= 1.0)) {
    return "duplicate: a probability in [0, 1], got " + std::to_string(duplicate);
  }
  if (!(reorder >= 0.0 && reorder <= 1.0)) {
    return "reorder: a probability in [0, 1], got " + std::to_string(reorder);
  }
  return {};
}

std::string FastDdsOptions::validate() const {
  if (domain_id < 0 || domain_id > 232) {
    return "domain_id: must be in [0, 232], got " + std::to_string(domain_id);
  }
  if (participant_profile != "igmpc_participant" &&
      participant_profile != "igmpc_participant_udp") {
    return "participant_profile: expected igmpc_participant or igmpc_participant_udp, got '" +
           participant_profile + "'";
  }
  if (participant_name.empty()) return "participant_name: must not be empty";
  if (!security_dir.empty() && security_identity.empty()) {
    return "security_identity: must be set with security_dir";
  }
  if (const std::string error = datagram_faults.validate(); !error.empty()) {
    return "datagram_faults." + error;
  }
  if (datagram_faults.any() && participant_profile != "igmpc_participant_udp") {
    return "datagram_faults: need participant_profile igmpc_participant_udp (--network udp): "
           "they are injected in the UDP transport, and shared memory would carry the traffic "
           "past them";
  }
  return {};
}

}  // namespace igmpc::dds
