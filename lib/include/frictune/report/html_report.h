#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace frictune {

// The result kinds that have a report page, sorted: compare, diagnose, identify,
// simulate, tune.
std::vector<std::string> ReportKinds();

// One self-contained HTML page showing `results`: uPlot (third_party/uplot, MIT licence,
// kept in the page), the page's script and styles, and the results themselves are inlined,
// so the file opens offline. `results` is one result JSON with its "kind" and "run"
// (report/run_info.h), or several simulate results, which the page overlays. Long series
// (more than 100 numbers) are embedded to 6 significant digits, which is what a chart can
// show; every other number is embedded as it is. Throws std::invalid_argument for no
// results, a result without a known "kind", mixed kinds, several results of a kind
// other than simulate, or a tune result without a key its page draws (docs/report.md lists
// them), naming the key and the command that writes a complete result.
std::string RenderHtmlReport(const std::vector<nlohmann::json>& results);

}  // namespace frictune
