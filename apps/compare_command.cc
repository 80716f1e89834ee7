#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "frictune/data/parse_number.h"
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

int RunCompare(CompareOptions options) {
  IdentifierSettings& settings = options.settings;
  const std::vector<std::string> methods = ParseMethodList(options.methods);
  Progress progress(!settings.quiet);
  PrepareRun(&progress, &settings);
  const LoadedProblem problem = LoadProblem(settings);
  const MethodComparison comparison =
      CompareMethods(problem.data, problem.model, problem.scale, problem.bounds, methods,
                     settings.pipeline);

  const Measurements& data = problem.data;
  const bool seeded = MethodsUseSeed(methods);
  std::cout << "frictune compare: " << data.source << " (" << data.size() << " rows: "
            << data.CountPositive() << " positive, " << data.CountNegative()
            << " negative speeds)"
            << (seeded ? ", seed " + std::to_string(settings.pipeline.ga.seed) : "") << "\n\n"
            << FormatComparisonTable(comparison);
  nlohmann::json json = ComparisonToJson(comparison);
  json["data"] = data.source;
  if (seeded) json["seed"] = settings.pipeline.ga.seed;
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
  options->methods = JoinText(DefaultComparisonMethods(), ",");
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
  command->callback([command, options, runner] {
    std::vector<std::string> methods;
    try {
      methods = ParseMethodList(options->methods);
    } catch (const std::invalid_argument& error) {
      throw CLI::ValidationError("--methods", error.what());
    }
    CheckOptionsApply(*command, "--methods", methods, options->settings);
    *runner = [options] { return RunCompare(*options); };
  });
}

}  // namespace frictune::cli
