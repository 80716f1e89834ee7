#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "frictune/identify/comparison.h"
#include "frictune/report/comparison_report.h"
#include "frictune/report/curves_json.h"
#include "identifier_options.h"

namespace frictune::cli {
namespace {

struct CompareOptions {
  IdentifierSettings settings;
  std::string methods;
};

std::string JoinMethods(const std::vector<std::string>& methods) {
  std::string list;
  for (const auto& method : methods) list += (list.empty() ? "" : ",") + method;
  return list;
}

int RunCompare(CompareOptions options) {
  IdentifierSettings& settings = options.settings;
  const std::vector<std::string> methods = ParseMethodList(options.methods);
  Progress progress(!settings.quiet);
  PrepareRun(&progress, &settings);
  const LoadedProblem problem = LoadProblem(settings);
  const MethodComparison comparison =
      CompareMethods(problem.data, problem.bounds, methods, settings.pipeline);

  const Measurements& data = problem.data;
  std::cout << "frictune compare: " << data.source << " (" << data.size() << " rows: "
            << data.CountPositive() << " positive, " << data.CountNegative()
            << " negative speeds), seed " << settings.pipeline.ga.seed << "\n\n"
            << FormatComparisonTable(comparison);
  nlohmann::json json = ComparisonToJson(comparison);
  json["data"] = data.source;
  json["seed"] = settings.pipeline.ga.seed;
  json["measurements"] = MeasurementsJson(data);
  for (std::size_t i = 0; i < comparison.fits.size(); ++i) {
    AddFitCurves(comparison.fits[i], data, &json["fits"][i]);
  }
  WriteResult("compare", data.source, json, settings.json_path, settings.report_path);
  return 0;
}

}  // namespace

void AddCompareCommand(CLI::App& app, Runner* runner) {
  auto options = std::make_shared<CompareOptions>();
  options->methods = JoinMethods(DefaultComparisonMethods());
  CLI::App* command = app.add_subcommand(
      "compare", "Run several identification methods on one sweep and rank them side by side");
  command->footer(
      "Run several identification methods on the same data and search box and put them\n"
      "side by side: for each, the parameters, J_e (eq. 29), RMS residual, evaluations, wall\n"
      "time and how far its J_e lies above the best one found. A method well above the best\n"
      "stopped in a local minimum or ran out of budget; trust the best.\n"
      "Method strings are those of 'frictune identify --method'.\n"
      "\nExample:\n  frictune compare data/table2_n100.csv --methods ga,ga+ceres,separable "
      "--json compare.json --report compare.html");
  command->add_option("--methods", options->methods, "Comma-separated methods")
      ->capture_default_str();
  AddIdentifierOptions(*command, &options->settings);
  command->callback([options, runner] {
    try {
      CheckMethods("--methods", ParseMethodList(options->methods), options->settings.pipeline);
    } catch (const std::invalid_argument& error) {
      throw CLI::ValidationError("--methods", error.what());
    }
    *runner = [options] { return RunCompare(*options); };
  });
}

}  // namespace frictune::cli
