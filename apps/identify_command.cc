#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.h"
#include "frictune/data/csv_reader.h"
#include "frictune/identify/bounds.h"
#include "frictune/identify/genetic_identifier.h"
#include "frictune/report/fit_json.h"
#include "frictune/report/fit_table.h"
#include "frictune/report/output_file.h"

namespace frictune::cli {
namespace {

struct IdentifyOptions {
  std::string data_path;
  std::string method = "ga";
  GeneticAlgorithm::Options ga;
  std::vector<std::string> bounds;
  Drive drive;
  std::string json_path;
  bool quiet = false;
};

double MeanAbsTorque(const Measurements& data) {
  double sum = 0.0;
  for (double t : data.torque) sum += std::abs(t);
  return sum / static_cast<double>(data.size());
}

int RunIdentify(IdentifyOptions options) {
  std::vector<std::string> warnings;
  const Measurements data = ReadMeasurementsCsv(options.data_path, options.drive, &warnings);
  CheckIdentifiable(data, &warnings);
  PrintWarnings(warnings);

  IdentifyProblem problem;
  problem.data = &data;
  problem.bounds = DefaultStribeckBounds(data);
  for (const auto& assignment : options.bounds) problem.bounds.Apply(assignment);
  problem.bounds.Validate();

  Progress progress(!options.quiet);
  options.ga.progress = [&progress, total = options.ga.generations](int generation, double best) {
    char text[96];
    std::snprintf(text, sizeof text, "generation %d/%d  best J_e %.6g", generation, total, best);
    progress.Update(text);
  };
  const GeneticIdentifier identifier(options.ga);
  Fit fit = identifier.Identify(problem);
  fit.notes.insert(fit.notes.end(), warnings.begin(), warnings.end());

  std::cout << "frictune identify: " << data.source << " (" << data.size() << " rows: "
            << data.CountPositive() << " positive, " << data.CountNegative()
            << " negative speeds)\n"
            << "method: ga (population " << options.ga.population << " in "
            << options.ga.islands << " islands, generations " << options.ga.generations
            << ", seed " << options.ga.seed << ")\n\n"
            << FormatFitTable(fit, MeanAbsTorque(data));
  if (!options.json_path.empty()) {
    nlohmann::json json = FitToJson(fit);
    json["data"] = data.source;
    json["seed"] = options.ga.seed;
    json["cost_history"] = fit.cost_history;
    WriteFileAtomically(options.json_path, json.dump(2) + "\n");
  }
  return 0;
}

}  // namespace

void AddIdentifyCommand(CLI::App& app, Runner* runner) {
  auto options = std::make_shared<IdentifyOptions>();
  CLI::App* command = app.add_subcommand(
      "identify", "Fit the asymmetric Stribeck friction model to a constant-speed sweep");
  command->footer(
      "DATA.csv has a 'speed' column [rad/s] and a 'torque' [N*m] or 'current' [A] column,\n"
      "one row per constant-speed run ('#' lines are comments). Current becomes torque\n"
      "through the drive, torque = i1*eta1*kT*current. The method minimises\n"
      "J_e = 1/2 sum (torque - T_f(speed))^2 (paper eq. 29) over the model of eq. (25).\n\n"
      "Example:\n  frictune identify data/example_sweep.csv --seed 3 --json fit.json");
  command->add_option("DATA.csv", options->data_path, "Measurement CSV")->required();
  command->add_option("--method", options->method, "Identification method")
      ->check(CLI::IsMember({"ga"}))
      ->capture_default_str();
  command->add_option("--population", options->ga.population, "GA population size M (paper: 300)")
      ->check(CLI::Range(2, 1000000))
      ->capture_default_str();
  command->add_option("--generations", options->ga.generations,
                      "GA generations T (paper: 10000)")
      ->check(CLI::Range(1, 100000000))
      ->capture_default_str();
  command->add_option("--islands", options->ga.islands,
                      "Subpopulations that breed apart and exchange their best (1 = one\n"
                      "panmictic population)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  command->add_option("--migration", options->ga.migration_interval,
                      "Generations between migrations of the islands' best individuals")
      ->check(CLI::Range(1, 100000000))
      ->capture_default_str();
  command->add_option("--crossover", options->ga.crossover_probability,
                      "Uniform crossover probability p_c (paper: 0.9)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  command->add_option("--mutation-start", options->ga.mutation_start,
                      "Mutation probability p_m at the first generation (paper: 0.1)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  command->add_option("--mutation-end", options->ga.mutation_end,
                      "Mutation probability p_m at the last generation (paper: 0.001)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  command->add_option("--stall", options->ga.stall_generations,
                      "Stop when J_e has not improved in this many generations (0 = off)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--seed", options->ga.seed, "Random seed; same seed, same result")
      ->capture_default_str();
  command->add_option("--threads", options->ga.threads,
                      "Threads for fitness evaluation (0 = all cores); never changes the result")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--bound", options->bounds,
                      "Search bounds of one parameter, NAME=LOWER:UPPER (repeatable);\n"
                      "defaults scale with the data: Fc,Fs in [0, 2 max|torque|],\n"
                      "vs in [min|speed|/10, 2 max|speed|], sigma in [0, 2 max|torque|/max|speed|]");
  AddDriveOptions(*command, &options->drive);
  command->add_option("--json", options->json_path, "Also write the fit as JSON to FILE");
  command->add_flag("--quiet", options->quiet, "No progress line on stderr");
  command->callback([options, runner] { *runner = [options] { return RunIdentify(*options); }; });
}

}  // namespace frictune::cli
