#pragma once

#include <string>

#include "igmpc/mission/mission_record.h"

namespace igmpc {

/// run.json: the MissionRecord as the Protobuf message igmpc.proto.RunRecord printed as JSON with
/// snake_case field names (docs/run-record.md). `include_timing` false drops the timing fields
/// (planning_seconds) so two runs of one seed compare equal.
std::string runRecordToJson(const MissionRecord& record, bool include_timing = true);

/// Parses run.json back (for experiments and reports). Throws std::runtime_error naming the file.
MissionRecord runRecordFromJson(const std::string& json, const std::string& source);

/// Writes run.json to `path` atomically (temporary file, then rename). Throws on I/O failure.
void writeRunRecord(const MissionRecord& record, const std::string& path);
MissionRecord readRunRecord(const std::string& path);

}  // namespace igmpc
