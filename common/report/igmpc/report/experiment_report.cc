// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/experiment_report.h"

#include "igmpc/report/html_page.h"

namespace igmpc {

std::string experimentReportHtml(const std::string& title, const ReportParameters& parameters,
                                 const std::vector<ReportTable>& tables,
                                 const std::vector<ReportFigure>& figures,
                                 const std::vector<ReportLink>& files) {
  report::HtmlPage page(title.empty() ? "igmpc experiment" : title, "igmpc experiment report");
  if (!parameters.empty()) {
    page.heading("Parameters");
    page.parameters(parameters, "", parameters.size() > 8 ? 2 : 1);
  }
  page.links(files);
  if (!tables.empty()) {
    page.heading("Results");
    for (const ReportTable& table : tables) page.table(table);
  }
  if (!figures.empty()) {
    page.heading("Figures");
    for (const ReportFigure& figure : figures) page.figure(figure);
  }
  return page.finish();
}

}  // namespace igmpc
