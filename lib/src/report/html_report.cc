#include "frictune/report/html_report.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "report_assets.h"

namespace frictune {
namespace {

// A series this long is for a chart; shorter arrays (bounds, intervals, gains) may end up
// in a table and keep every digit.
constexpr std::size_t kSeriesLength = 100;

double SixDigits(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return std::strtod(text, nullptr);
}

// Rounds the numbers of long arrays, recursively; nlohmann writes the shortest text that
// reads back as the rounded double, so the page carries about 9 characters per sample.
void RoundSeries(nlohmann::json* json) {
  if (json->is_object()) {
    for (auto& [key, value] : json->items()) RoundSeries(&value);
  } else if (json->is_array()) {
    const bool series = json->size() > kSeriesLength;
    for (auto& value : *json) {
      if (series && value.is_number_float() && std::isfinite(value.get<double>())) {
        value = SixDigits(value.get<double>());
      } else {
        RoundSeries(&value);
      }
    }
  }
}

std::string EscapeHtml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// JSON inside <script type="application/json">: every '<' (only ever inside a string)
// becomes \u003c, so no "</script>" or "<!--" in the data can end the element.
std::string ScriptSafeJson(const nlohmann::json& json) {
  const std::string text = json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

std::string KindOf(const nlohmann::json& result) {
  if (!result.is_object() || !result.contains("kind") || !result.at("kind").is_string()) {
    throw std::invalid_argument(
        "a result without a \"kind\" key (write it with a frictune command's --json)");
  }
  const std::string kind = result.at("kind").get<std::string>();
  for (const std::string& known : ReportKinds()) {
    if (kind == known) return kind;
  }
  throw std::invalid_argument("no report page for results of kind '" + kind + "'");
}

// The first of `keys` (paths of object keys, "*" for every element of an array) that
// `json` lacks, written as "scenarios[2].before.trajectory"; empty when it has them all.
std::string FirstMissing(const nlohmann::json& json, const std::vector<std::string>& keys,
                         std::size_t depth = 0, const std::string& path = "") {
  if (depth == keys.size()) return "";
  if (keys[depth] == "*") {
    if (!json.is_array()) return path;
    for (std::size_t i = 0; i < json.size(); ++i) {
      const std::string missing =
          FirstMissing(json[i], keys, depth + 1, path + "[" + std::to_string(i) + "]");
      if (!missing.empty()) return missing;
    }
    return "";
  }
  const std::string here = path.empty() ? keys[depth] : path + "." + keys[depth];
  if (!json.is_object() || !json.contains(keys[depth])) return here;
  return FirstMissing(json.at(keys[depth]), keys, depth + 1, here);
}

// What a page draws that a result of another tool or an older frictune may lack, and
// the command that writes a complete result.
struct PageKeys {
  const char* kind;
  const char* command;
  std::vector<std::vector<std::string>> keys;
};

const std::vector<PageKeys>& RequiredKeys() {
  static const std::vector<PageKeys> required = {
      {"tune", "frictune tune --json FILE",
       {{"gains"}, {"gains_before"}, {"objective_before"}, {"objective_after"},
        {"objective_history"}, {"optimizer"}, {"scenarios"},
        {"scenarios", "*", "before", "metrics"}, {"scenarios", "*", "before", "trajectory"},
        {"scenarios", "*", "after", "metrics"}, {"scenarios", "*", "after", "trajectory"}}},
  };
  return required;
}

void RequirePageKeys(const std::string& kind, const nlohmann::json& result) {
  for (const PageKeys& page : RequiredKeys()) {
    if (kind != page.kind) continue;
    for (const std::vector<std::string>& keys : page.keys) {
      const std::string missing = FirstMissing(result, keys);
      if (!missing.empty()) {
        throw std::invalid_argument("a " + kind + " result without '" + missing +
                                    "', which its page draws; '" + page.command +
                                    "' writes a complete one");
      }
    }
  }
}

}  // namespace

std::vector<std::string> ReportKinds() {
  std::vector<std::string> kinds;
  for (const internal::ReportPage& page : internal::ReportPages()) kinds.push_back(page.kind);
  return kinds;
}

std::string RenderHtmlReport(const std::vector<nlohmann::json>& results) {
  if (results.empty()) throw std::invalid_argument("no results to report");
  const std::string kind = KindOf(results.front());
  for (const nlohmann::json& result : results) {
    if (KindOf(result) != kind) {
      throw std::invalid_argument("results of kinds '" + kind + "' and '" + KindOf(result) +
                                  "' cannot share one report");
    }
  }
  if (results.size() > 1 && kind != "simulate") {
    throw std::invalid_argument("only simulate results can be overlaid; got " +
                                std::to_string(results.size()) + " " + kind + " results");
  }
  for (const nlohmann::json& result : results) RequirePageKeys(kind, result);
  nlohmann::json data = results;
  RoundSeries(&data);

  const nlohmann::json run = results.front().value("run", nlohmann::json::object());
  const std::string input = run.value("input", "");
  const std::string title = "frictune " + kind + (input.empty() ? "" : ": " + input);
  std::string page;
  page += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  page += "<meta name=\"generator\" content=\"frictune " + EscapeHtml(run.value("version", "")) +
          "\">\n";
  page += "<title>" + EscapeHtml(title) + "</title>\n";
  page += "<style>\n" + std::string(internal::kUplotCss) + "\n" + internal::kReportCss +
          "</style>\n</head>\n<body>\n";
  // Errors are collected from the first script on, so a failing page says why.
  page += "<script>window.frictuneErrors = [];\n"
          "window.addEventListener('error', (e) => frictuneErrors.push(String(e.message)));\n"
          "const frictuneConsoleError = console.error;\n"
          "console.error = (...a) => { frictuneErrors.push(a.join(' ')); frictuneConsoleError(...a); };\n"
          "</script>\n";
  page += "<main id=\"report\"></main>\n<pre id=\"frictune-status\"></pre>\n";
  page += "<script type=\"application/json\" id=\"frictune-results\">" + ScriptSafeJson(data) +
          "</script>\n";
  page += "<!-- uPlot, inlined. Its licence:\n" + std::string(internal::kUplotLicense) +
          "-->\n<script>\n" + internal::kUplotJs + "\n</script>\n";
  page += "<script>\n" + std::string(internal::kReportJs) + "</script>\n";
  for (const internal::ReportPage& report_page : internal::ReportPages()) {
    page += "<script>\n" + std::string(report_page.script) + "</script>\n";
  }
  page += "<script>\n"
          "try { FrictuneReport.render(frictuneErrors); } catch (e) {\n"
          "  frictuneErrors.push(String(e));\n"
          "  document.getElementById('report').textContent = 'This report failed: ' + e;\n"
          "  document.getElementById('frictune-status').textContent =\n"
          "      JSON.stringify({charts: 0, errors: frictuneErrors});\n"
          "}\n</script>\n</body>\n</html>\n";
  return page;
}

}  // namespace frictune
