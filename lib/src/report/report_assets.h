#pragma once

#include <vector>

namespace frictune::internal {

// The scripts and styles every HTML report inlines, compiled in from third_party/uplot
// and lib/src/report/html by cmake/embed_report_assets.cmake.
extern const char kUplotJs[];
extern const char kUplotCss[];
extern const char kUplotLicense[];
extern const char kReportCss[];
extern const char kReportJs[];

// One page per result kind (html/pages/KIND.js), sorted by kind.
struct ReportPage {
  const char* kind;    // "identify", "compare", ...
  const char* script;  // defines FrictuneReport.page(kind, results => spec)
};
const std::vector<ReportPage>& ReportPages();

}  // namespace frictune::internal
