#include "frictune/report/comparison_report.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "frictune/report/fit_json.h"

namespace frictune {
namespace {

constexpr int kLabelWidth = 22;

void Row(std::ostringstream& out, const std::string& label, const std::vector<std::string>& cells,
         const std::vector<int>& widths) {
  char text[64];
  std::snprintf(text, sizeof text, "%-*s", kLabelWidth, label.c_str());
  out << text;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    std::snprintf(text, sizeof text, " %*s", widths[c], cells[c].c_str());
    out << text;
  }
  out << '\n';
}

std::string Cell(const char* format, double value) {
  char text[48];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace

std::string FormatComparisonTable(const MethodComparison& comparison) {
  const auto& fits = comparison.fits;
  std::vector<int> widths;
  std::vector<std::string> header;
  for (std::size_t c = 0; c < fits.size(); ++c) {
    header.push_back(fits[c].method + (c == comparison.best ? " *" : ""));
    widths.push_back(std::max<int>(12, static_cast<int>(header.back().size())));
  }
  std::ostringstream out;
  Row(out, "", header, widths);
  // Every method fitted the same model, so the first fit's layout names every row.
  const ParameterLayout& layout = fits.front().layout;
  for (int i = 0; i < layout.size(); ++i) {
    std::vector<std::string> cells;
    for (const auto& fit : fits) {
      cells.push_back(fit.identified[i] ? Cell("%.6g", fit.params[i]) : "(no data)");
    }
    Row(out, layout[i].name + " [" + layout[i].unit + "]", cells, widths);
  }
  std::vector<std::string> cost, rms, evaluations, seconds, excess;
  for (std::size_t c = 0; c < fits.size(); ++c) {
    cost.push_back(Cell("%.8g", fits[c].cost));
    rms.push_back(Cell("%.6g", fits[c].rms));
    evaluations.push_back(std::to_string(fits[c].evaluations));
    seconds.push_back(fits[c].seconds < 0.1 ? Cell("%.3g ms", 1e3 * fits[c].seconds)
                                            : Cell("%.3g s", fits[c].seconds));
    excess.push_back(c == comparison.best ? "best" : Cell("%+.3g", comparison.ExcessOverBest(c)));
  }
  Row(out, "J_e [N^2*m^2]", cost, widths);
  Row(out, "RMS [N*m]", rms, widths);
  Row(out, "evaluations", evaluations, widths);
  Row(out, "wall time", seconds, widths);
  Row(out, "J_e above best (rel.)", excess, widths);
  out << "* lowest J_e (eq. 29). J_e above best = (J_e - J_e,best) / J_e,best.\n";
  return out.str();
}

nlohmann::json ComparisonToJson(const MethodComparison& comparison) {
  nlohmann::json fits = nlohmann::json::array();
  for (std::size_t c = 0; c < comparison.fits.size(); ++c) {
    nlohmann::json fit = FitToJson(comparison.fits[c]);
    fit["cost_above_best"] = comparison.ExcessOverBest(c);
    fits.push_back(fit);
  }
  return {{"fits", fits}, {"best", comparison.fits.at(comparison.best).method}};
}

}  // namespace frictune
