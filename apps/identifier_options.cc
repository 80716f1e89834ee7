#include "identifier_options.h"

#include <cstdio>
#include <map>

#include "frictune/data/csv_text.h"

namespace frictune::cli {

void AddIdentifierOptions(CLI::App& command, IdentifierSettings* settings) {
  command.add_option("DATA.csv", settings->data_path, "Measurement CSV")->required();
  command.add_option("--json", settings->json_path, "Also write the result as JSON to FILE");
  command.add_flag("--quiet", settings->quiet, "No progress line on stderr");
  AddFitOptions(command, settings);
}

void AddFitOptions(CLI::App& command, IdentifierSettings* settings) {
  PipelineOptions& p = settings->pipeline;
  command.add_option("--seed", p.ga.seed, "Random seed (GA and stochastic NLopt algorithms)")
      ->capture_default_str();
  command.add_option("--bound", settings->bounds,
                     "Search bounds of one parameter, NAME=LOWER:UPPER (repeatable);\n"
                     "defaults scale with the data: Fc,Fs in [0, 2 max|torque|],\n"
                     "vs in [min|speed|/10, 2 max|speed|], sigma in [0, 2 max|torque|/max|speed|]");
  AddDriveOptions(command, &settings->drive);

  const std::string ga = "GA (ga)";
  command.add_option("--population", p.ga.population, "GA population size M (paper: 300)")
      ->check(CLI::Range(2, 1000000))
      ->capture_default_str()
      ->group(ga);
  command.add_option("--generations", p.ga.generations, "GA generations T (paper: 10000)")
      ->check(CLI::Range(1, 100000000))
      ->capture_default_str()
      ->group(ga);
  command.add_option("--islands", p.ga.islands,
                     "Subpopulations that breed apart and exchange their best (1 = one\n"
                     "panmictic population)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str()
      ->group(ga);
  command.add_option("--migration", p.ga.migration_interval,
                     "Generations between migrations of the islands' best individuals")
      ->check(CLI::Range(1, 100000000))
      ->capture_default_str()
      ->group(ga);
  command.add_option("--crossover", p.ga.crossover_probability,
                     "Uniform crossover probability p_c (paper: 0.9)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str()
      ->group(ga);
  command.add_option("--mutation-start", p.ga.mutation_start,
                     "Mutation probability p_m at the first generation (paper: 0.1)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str()
      ->group(ga);
  command.add_option("--mutation-end", p.ga.mutation_end,
                     "Mutation probability p_m at the last generation (paper: 0.001)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str()
      ->group(ga);
  command.add_option("--stall", p.ga.stall_generations,
                     "Stop when J_e has not improved in this many generations (0 = off)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str()
      ->group(ga);
  command.add_option("--threads", p.ga.threads,
                     "Threads for fitness evaluation (0 = all cores); never changes the result")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str()
      ->group(ga);

  const std::string ceres = "Ceres (ceres)";
  const std::map<std::string, CeresIdentifier::TrustRegion> strategies = {
      {"levenberg-marquardt", CeresIdentifier::TrustRegion::kLevenbergMarquardt},
      {"dogleg", CeresIdentifier::TrustRegion::kDogleg}};
  command.add_option("--trust-region", p.ceres.trust_region, "levenberg-marquardt or dogleg")
      ->transform(CLI::CheckedTransformer(strategies))
      ->default_str("levenberg-marquardt")
      ->group(ceres);
  const std::map<std::string, CeresIdentifier::Loss> losses = {
      {"none", CeresIdentifier::Loss::kNone},
      {"huber", CeresIdentifier::Loss::kHuber},
      {"cauchy", CeresIdentifier::Loss::kCauchy}};
  command.add_option("--loss", p.ceres.loss,
                     "Robust loss against outliers: none, huber or cauchy (ceres stages only)")
      ->transform(CLI::CheckedTransformer(losses))
      ->default_str("none")
      ->group(ceres);
  command.add_option("--loss-scale", p.ceres.loss_scale,
                     "Residual [N*m] where the loss starts to discount a row (0 = 1 % of max|torque|)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str()
      ->group(ceres);
  command.add_option("--max-iterations", p.ceres.max_iterations, "Ceres iteration limit")
      ->check(CLI::PositiveNumber)
      ->capture_default_str()
      ->group(ceres);
  command.add_option("--function-tolerance", p.ceres.function_tolerance,
                     "Ceres stops when |delta cost| / cost falls below this")
      ->check(CLI::PositiveNumber)
      ->capture_default_str()
      ->group(ceres);
  command.add_option("--gradient-tolerance", p.ceres.gradient_tolerance,
                     "Ceres stops when the max |projected gradient| falls below this")
      ->check(CLI::PositiveNumber)
      ->capture_default_str()
      ->group(ceres);
  command.add_option("--parameter-tolerance", p.ceres.parameter_tolerance,
                     "Ceres stops when the relative step falls below this")
      ->check(CLI::PositiveNumber)
      ->capture_default_str()
      ->group(ceres);

  const std::string nlopt = "NLopt (nlopt:ALGORITHM)";
  command.add_option("--local", p.nlopt.local_algorithm,
                     "Local algorithm inside G_MLSL* and AUGLAG*")
      ->capture_default_str()
      ->group(nlopt);
  command.add_option("--max-evaluations", p.nlopt.max_evaluations, "NLopt evaluation budget")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{2000000000}))
      ->capture_default_str()
      ->group(nlopt);
  command.add_option("--xtol", p.nlopt.relative_x_tolerance, "NLopt relative x tolerance")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str()
      ->group(nlopt);
  command.add_option("--ftol", p.nlopt.relative_f_tolerance, "NLopt relative J_e tolerance")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str()
      ->group(nlopt);
}

void PrepareRun(Progress* progress, IdentifierSettings* settings) {
  PipelineOptions& p = settings->pipeline;
  p.nlopt.seed = p.ga.seed;
  p.ga.progress = [progress, total = p.ga.generations](int generation, double best) {
    char text[96];
    std::snprintf(text, sizeof text, "ga generation %d/%d  best J_e %.6g", generation, total, best);
    progress->Update(text);
  };
}

void CheckMethods(const std::string& option, const std::vector<std::string>& methods,
                  const PipelineOptions& options) {
  try {
    for (const auto& method : methods) IdentificationPipeline pipeline(method, options);
  } catch (const std::invalid_argument& error) {
    throw CLI::ValidationError(option, error.what());
  }
}

LoadedProblem LoadProblem(const IdentifierSettings& settings) {
  LoadedProblem problem = PrepareIdentifyInput(ReadTextFile(settings.data_path),
                                               settings.data_path, settings.drive,
                                               settings.bounds);
  PrintWarnings(problem.warnings);
  return problem;
}

}  // namespace frictune::cli
