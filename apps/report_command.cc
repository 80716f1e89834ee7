#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.h"
#include "frictune/data/parse_number.h"
#include "frictune/friction/model_json.h"
#include "frictune/report/html_report.h"
#include "frictune/report/output_file.h"

namespace frictune::cli {
namespace {

struct ReportOptions {
  std::vector<std::string> result_paths;
  std::string output_path;
};

int RunReport(const ReportOptions& options) {
  std::vector<nlohmann::json> results;
  for (const std::string& path : options.result_paths) results.push_back(ReadJsonFile(path));
  std::string page;
  try {
    page = RenderHtmlReport(results);
  } catch (const std::invalid_argument& error) {
    // Name the files: the message alone does not say which result was wrong.
    throw std::invalid_argument(JoinText(options.result_paths, ", ") + ": " + error.what());
  }
  WriteFileAtomically(options.output_path, page);
  std::cout << "report: " << options.output_path << " (" << page.size() / 1024 << " KiB)\n";
  return 0;
}

std::string KindList() { return JoinText(ReportKinds(), ", "); }

}  // namespace

void AddReportCommand(CLI::App& app, Runner* runner) {
  auto options = std::make_shared<ReportOptions>();
  CLI::App* command = app.add_subcommand(
      "report", "Render a saved result (a command's --json) as an interactive HTML report");
  command->footer(
      "The page is one file that opens offline in any browser: charts that zoom (drag;\n"
      "double-click resets), show values under the cursor, hide a series when its legend\n"
      "entry is clicked, and switch speed axes between linear and logarithmic; and the\n"
      "tables of the result. Kinds with a page: " + KindList() + ".\n"
      "Several simulate results are overlaid on one page (e.g. two controllers).\n"
      "\nExamples:\n"
      "  frictune identify data/example_sweep.csv --json fit.json\n"
      "  frictune report fit.json -o fit.html\n"
      "  frictune simulate --controller anftsm --load 1 --json anftsm.json\n"
      "  frictune simulate --controller smc --load 1 --json smc.json\n"
      "  frictune report anftsm.json smc.json -o controllers.html");
  command->add_option("RESULT.json", options->result_paths, "Result JSON files")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("-o,--output", options->output_path, "HTML file to write")
      ->required()
      ->check(OutputFile());
  command->callback([options, runner] { *runner = [options] { return RunReport(*options); }; });
}

}  // namespace frictune::cli
