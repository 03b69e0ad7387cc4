#pragma once

// Private to igmpc_dds: shared set-up of the Fast DDS participant factory.

#include <string>

namespace igmpc::dds {

/// Once per process: routes Fast DDS's log to igmpc::log() and loads the QoS profiles (the named
/// file; else FASTRTPS_DEFAULT_PROFILES_FILE or DEFAULT_FASTRTPS_PROFILES.xml; else the built-in
/// copy). Throws std::runtime_error if they do not load, or if a later call names another file.
void prepareFastDdsFactory(const std::string& profiles_file);

}  // namespace igmpc::dds
