// SPDX-License-Identifier: Apache-2.0
#pragma once

// Internal to igmpc::dds: the content filter of a reader of one robot's samples. Includes Fast
// DDS headers, so no public header includes it.

#include <fastdds/dds/topic/IContentFilter.hpp>
#include <fastdds/dds/topic/IContentFilterFactory.hpp>

#include <cstdint>
#include <optional>

namespace igmpc::dds {

/// The filter class every FastDdsTransport participant registers: "robot = %0" on a wire type
/// whose first member is `long robot` (idl/igmpc.idl: poses, camera observations,
/// contributions, detections, step reports, plans, commands, the SPLAM topics). It reads those
/// four bytes of the serialised sample, so a writer evaluates it for each matched reader without
/// deserialising anything (Fast DDS's SQL filter, DDSSQL, needs type objects, which igmpc does
/// not generate: docs/runtime.md, "Generic DDS tools and type objects").
inline constexpr const char* kRobotFilterClass = "IGMPC_ROBOT";

/// The robot of a serialised sample of such a type: the 32-bit integer after the 4-byte CDR
/// encapsulation header, in the byte order the header names. None for another encapsulation
/// (parameter lists, XCDR2) or a payload too short to hold it.
std::optional<std::int32_t> serialisedRobot(const unsigned char* data, std::uint32_t length);

/// Makes the filters of kRobotFilterClass. Stateless: one instance serves every participant.
class RobotContentFilterFactory final : public eprosima::fastdds::dds::IContentFilterFactory {
 public:
  /// Accepts the expression "robot = %0" with one parameter, a robot id, on the wire types whose
  /// first member is the robot; RETCODE_BAD_PARAMETER otherwise.
  ReturnCode_t create_content_filter(
      const char* filter_class_name, const char* type_name,
      const eprosima::fastdds::dds::TopicDataType* data_type, const char* filter_expression,
      const ParameterSeq& filter_parameters,
      eprosima::fastdds::dds::IContentFilter*& filter_instance) override;
  ReturnCode_t delete_content_filter(
      const char* filter_class_name,
      eprosima::fastdds::dds::IContentFilter* filter_instance) override;

  /// The one instance.
  static RobotContentFilterFactory& instance();
};

}  // namespace igmpc::dds
