// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string_view>

namespace igmpc::dds {

/// deploy/fastdds_profiles.xml as it was when the binary was built: the QoS a process uses when
/// neither --qos nor FASTRTPS_DEFAULT_PROFILES_FILE names a file.
std::string_view defaultProfilesXml();

}  // namespace igmpc::dds
