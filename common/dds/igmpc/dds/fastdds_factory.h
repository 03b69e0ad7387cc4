// SPDX-License-Identifier: Apache-2.0
#pragma once

// Private to igmpc_dds: shared set-up of the Fast DDS participant factory.

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <memory>
#include <string>

#include "igmpc/dds/datagram_fault_transport.h"
#include "igmpc/dds/fastdds_options.h"

namespace igmpc::dds {

/// Once per process: routes Fast DDS's log to igmpc::log() and loads the QoS profiles (the named
/// file; else FASTRTPS_DEFAULT_PROFILES_FILE or DEFAULT_FASTRTPS_PROFILES.xml; else the built-in
/// copy). Throws std::runtime_error if they do not load, or if a later call names another file.
void prepareFastDdsFactory(const std::string& profiles_file);

/// Sets the DDS-Security properties of `qos` from options.security_dir and
/// options.security_identity (nothing when security_dir is empty). Throws InvalidArgument
/// naming the first file missing from the folder.
void applySecurity(const FastDdsOptions& options,
                   eprosima::fastdds::dds::DomainParticipantQos& qos);

/// With options.datagram_faults on: wraps each UDPv4 transport of `qos` (the profile's, with its
/// settings) in a DatagramFaultTransport, turns the builtin transports off, and turns Fast DDS's
/// intraprocess delivery off for the whole process, so that participants of one process (the
/// tests) also talk through the faulty transport. Returns the transport's counters; null (and
/// `qos` untouched) when the faults are off.
std::shared_ptr<DatagramFaultCounters> applyDatagramFaults(
    const FastDdsOptions& options, eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace igmpc::dds
