// SPDX-License-Identifier: Apache-2.0
#include "igmpc/dds/robot_content_filter.h"

#include <charconv>
#include <cstring>
#include <set>
#include <string>
#include <string_view>

namespace igmpc::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;

/// The wire types (fastddsgen names) whose first member is `long robot`.
bool robotComesFirst(std::string_view type_name) {
  static const std::set<std::string_view> kTypes = {"igmpc::msg::UavPose",
                                                    "igmpc::msg::CameraObservations",
                                                    "igmpc::msg::InformationContribution",
                                                    "igmpc::msg::Detection",
                                                    "igmpc::msg::StepReport",
                                                    "igmpc::msg::Plan",
                                                    "igmpc::msg::Command",
                                                    "igmpc::msg::PlanarPoseTruth",
                                                    "igmpc::msg::RangeBearingObservations",
                                                    "igmpc::msg::UnicycleCommand"};
  return kTypes.count(type_name) > 0;
}

class RobotContentFilter final : public fdds::IContentFilter {
 public:
  explicit RobotContentFilter(std::int32_t robot) : robot_(robot) {}

  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo&,
                const GUID_t&) const override {
    const std::optional<std::int32_t> robot = serialisedRobot(payload.data, payload.length);
    // Unknown layout: pass it on; the reader's own check drops another robot's sample.
    return !robot || *robot == robot_;
  }

 private:
  std::int32_t robot_;
};

}  // namespace

std::optional<std::int32_t> serialisedRobot(const unsigned char* data, std::uint32_t length) {
  // The encapsulation header: 0x0000 plain CDR big endian, 0x0001 little endian.
  if (data == nullptr || length < 8 || data[0] != 0 || data[1] > 1) return std::nullopt;
  const bool little_endian = data[1] == 1;
  std::uint32_t value = 0;
  for (int byte = 0; byte < 4; ++byte) {
    const std::uint32_t part = data[4 + (little_endian ? byte : 3 - byte)];
    value |= part << (8 * byte);
  }
  std::int32_t robot = 0;
  std::memcpy(&robot, &value, sizeof robot);
  return robot;
}

ReturnCode_t RobotContentFilterFactory::create_content_filter(
    const char*, const char* type_name, const fdds::TopicDataType*, const char* filter_expression,
    const ParameterSeq& filter_parameters, fdds::IContentFilter*& filter_instance) {
  if (type_name == nullptr || !robotComesFirst(type_name) || filter_expression == nullptr ||
      std::string_view(filter_expression) != "robot = %0" || filter_parameters.length() != 1) {
    return ReturnCode_t::RETCODE_BAD_PARAMETER;
  }
  const std::string_view text(filter_parameters[0]);
  std::int32_t robot = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), robot);
  if (error != std::errc() || end != text.data() + text.size()) {
    return ReturnCode_t::RETCODE_BAD_PARAMETER;
  }
  // An update of the parameters hands the previous instance back (ours): replace it.
  delete static_cast<RobotContentFilter*>(filter_instance);
  filter_instance = new RobotContentFilter(robot);
  return ReturnCode_t::RETCODE_OK;
}

ReturnCode_t RobotContentFilterFactory::delete_content_filter(
    const char*, fdds::IContentFilter* filter_instance) {
  delete static_cast<RobotContentFilter*>(filter_instance);
  return ReturnCode_t::RETCODE_OK;
}

RobotContentFilterFactory& RobotContentFilterFactory::instance() {
  static RobotContentFilterFactory factory;
  return factory;
}

}  // namespace igmpc::dds
