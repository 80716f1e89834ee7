#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "frictune/identify/pipeline.h"
#include "frictune/report/curves_json.h"
#include "frictune/report/fit_json.h"
#include "frictune/report/fit_table.h"
#include "identifier_options.h"

namespace frictune::cli {
namespace {

struct IdentifyOptions {
  IdentifierSettings settings;
  std::string method = "ga";
};

// The GA's size for a method with a GA stage, and the seed for one that uses it:
// " (population 300 in 4 islands, generations 10000, seed 1)"; empty for a deterministic
// method.
std::string MethodSummary(const std::string& method, const IdentifierSettings& settings) {
  if (!MethodsUseSeed({method})) return "";
  std::string summary;
  if (method == "ga" || method.rfind("ga+", 0) == 0) {
    const GeneticAlgorithm::Options& ga = settings.pipeline.ga;
    summary = "population " + std::to_string(ga.population) + " in " +
              std::to_string(ga.islands) + (ga.islands == 1 ? " island" : " islands") +
              ", generations " +
              std::to_string(ga.generations) + ", ";
  }
  return " (" + summary + "seed " + std::to_string(settings.pipeline.ga.seed) + ")";
}

int RunIdentify(IdentifyOptions options) {
  IdentifierSettings& settings = options.settings;
  Progress progress(!settings.quiet);
  PrepareRun(&progress, &settings);
  const IdentificationPipeline pipeline(options.method, settings.pipeline);
  const LoadedProblem problem = LoadProblem(settings);
  Fit fit = pipeline.Identify(problem.data, problem.model, problem.scale, problem.bounds);
  fit.notes.insert(fit.notes.end(), problem.warnings.begin(), problem.warnings.end());

  const Measurements& data = problem.data;
  std::cout << "frictune identify: " << data.source << " (" << data.size() << " rows: "
            << data.CountPositive() << " positive, " << data.CountNegative()
            << " negative speeds)\n"
            << "method: " << options.method << MethodSummary(options.method, settings) << "\n\n"
            << FormatFitTable(fit, data.MeanAbsTorque());
  nlohmann::json json = FitToJson(fit);
  json["data"] = data.source;
  if (MethodsUseSeed({options.method})) json["seed"] = settings.pipeline.ga.seed;
  json["measurements"] = MeasurementsJson(data);
  AddFitCurves(fit, data, &json);
  WriteResult("identify", data.source, json, settings.json_path, settings.report_path);
  return 0;
}

}  // namespace

void AddIdentifyCommand(CLI::App& app, Runner* runner) {
  auto options = std::make_shared<IdentifyOptions>();
  CLI::App* command = app.add_subcommand(
      "identify", "Fit the asymmetric Stribeck friction model to a constant-speed sweep");
  command->footer(
      "DATA.csv has a 'speed' column [rad/s] and a 'torque' [N*m] or 'current' [A] column;\n"
      "current becomes torque = i1*eta1*kT*current. Every method minimises J_e of eq. (29)\n"
      "inside the search box and reports each parameter's standard error and 95 % interval,\n"
      "or why it is poorly identified. --add fits effects beside the base model (position\n"
      "ripple, temperature, payload, inertia, LuGre...; 'frictune effects' lists them).\n"
      "Methods (stages joined by '+'; each refinement starts from the previous result):\n"
      "  ga               the paper's genetic algorithm (global)\n"
      "  separable        exact global least squares (variable projection; not lugre)\n"
      "  ceres            Ceres nonlinear least squares, autodiff, optional robust loss\n"
      "  nlopt:ALGORITHM  any NLopt algorithm, e.g. nlopt:LN_BOBYQA, nlopt:LD_LBFGS\n"
      "  ga+ceres, ga+nlopt:ALGORITHM, separable+ceres, ...\n"
      "A global stage (ga, separable, nlopt:GN_*, nlopt:G_MLSL*) takes no start point,\n"
      "so it can only come first.\n"
      "\nExamples:\n  frictune identify data/table2_n100.csv --method separable\n"
      "  frictune identify data/example_sweep.csv --method ga+ceres --seed 3 --json fit.json\n"
      "  frictune identify log.csv --add position-ripple,quadratic-viscous --method separable\n"
      "  frictune identify data/example_sweep.csv --report fit.html");
  command->add_option("--method", options->method,
                      "ga | separable | ceres | nlopt:ALGORITHM | ga+ceres | ga+nlopt:ALGORITHM")
      ->capture_default_str();
  AddIdentifierOptions(*command, &options->settings);
  command->callback([command, options, runner] {
    CheckOptionsApply(*command, "--method", {options->method}, options->settings);
    *runner = [options] { return RunIdentify(*options); };
  });
}

}  // namespace frictune::cli
