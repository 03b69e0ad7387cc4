// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>

#include "igmpc/mission/mission_record.h"

namespace igmpc {

/// run.json: the MissionRecord as the Protobuf message igmpc.proto.RunRecord printed as JSON with
/// snake_case field names and every field present (docs/run-record.md). Per-step poses, controls
/// and estimates become flat row-major lists with their width beside them; doubles print with
/// enough digits to read back exactly. `include_timing` false drops the timing fields
/// (planning_seconds is written empty) so two runs of one seed compare equal.
/// Throws InvalidArgument if a track's rows differ in width (they cannot be flattened), and
/// std::runtime_error naming the field and the step if a number is NaN or infinite, or naming
/// the target if its final information or covariance matrix has a negative eigenvalue: such a
/// record comes from arithmetic that broke down and is never written (its summary would look
/// plausible).
std::string runRecordToJson(const MissionRecord& record, bool include_timing = true);

/// Parses run.json back (for experiments and reports): exactly the record that was written.
/// Unknown fields, another format version or inconsistent sizes throw std::runtime_error whose
/// message starts with `source`.
MissionRecord runRecordFromJson(const std::string& json, const std::string& source);

/// Writes run.json (with timing) to `path` atomically: a temporary sibling is written, flushed
/// to disk and renamed over `path`. The folder must exist. Throws std::runtime_error
/// "PATH: cannot write: <reason>" on I/O failure.
void writeRunRecord(const MissionRecord& record, const std::string& path);

/// Reads a run.json written by writeRunRecord. Throws std::runtime_error naming the file.
MissionRecord readRunRecord(const std::string& path);

}  // namespace igmpc
