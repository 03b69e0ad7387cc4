// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <string>

#include "igmpc/report/report_content.h"

namespace igmpc {

/// `table` as a GitHub Markdown table (the caption in bold above it), for table.md and bench.md.
/// Columns from `first_right_aligned` on are right-aligned (numbers); cells are written as they
/// are.
std::string markdownTable(const ReportTable& table, std::size_t first_right_aligned = SIZE_MAX);

}  // namespace igmpc
