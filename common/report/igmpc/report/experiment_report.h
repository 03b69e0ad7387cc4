// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <vector>

#include "igmpc/report/report_content.h"

namespace igmpc {

/// One self-contained HTML page for an experiment (many runs): the title, the parameters table,
/// links to the files beside it (results.csv, table.md, ...), then every table and every figure
/// in order. Same guarantees as runReportHtml().
std::string experimentReportHtml(const std::string& title, const ReportParameters& parameters,
                                 const std::vector<ReportTable>& tables,
                                 const std::vector<ReportFigure>& figures,
                                 const std::vector<ReportLink>& files = {});

}  // namespace igmpc
