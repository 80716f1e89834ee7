#include "identifier_options.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>

#include "frictune/data/csv_reader.h"
#include "frictune/data/csv_text.h"
#include "frictune/identify/bounds.h"
#include "frictune/identify/separable_identifier.h"

namespace frictune::cli {
namespace {

// The option groups of the three configurable kinds of stage, and how a stage of that
// kind is written in a method string: the whole stage, or its prefix ("nlopt:LN_BOBYQA").
struct StageGroup {
  const char* group;
  const char* stage;
  bool prefix;
};
constexpr StageGroup kGa{"GA (ga)", "ga", false};
constexpr StageGroup kCeres{"Ceres (ceres)", "ceres", false};
constexpr StageGroup kNlopt{"NLopt (nlopt:ALGORITHM)", "nlopt:", true};

std::vector<std::string> Stages(const std::string& method) {
  std::vector<std::string> stages;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = method.find('+', begin);
    stages.push_back(method.substr(begin, end == std::string::npos ? end : end - begin));
    if (end == std::string::npos) return stages;
    begin = end + 1;
  }
}

bool IsStage(const std::string& stage, const StageGroup& kind) {
  return kind.prefix ? stage.rfind(kind.stage, 0) == 0 : stage == kind.stage;
}

bool AnyStage(const std::vector<std::string>& methods, const StageGroup& kind) {
  for (const auto& method : methods) {
    for (const auto& stage : Stages(method)) {
      if (IsStage(stage, kind)) return true;
    }
  }
  return false;
}

std::string JoinQuoted(const std::vector<std::string>& methods) {
  std::string list;
  for (const auto& method : methods) list += (list.empty() ? "'" : ", '") + method + "'";
  return list;
}

}  // namespace

void AddIdentifierOptions(CLI::App& command, IdentifierSettings* settings) {
  command.add_option("DATA.csv", settings->data_path, "Measurement CSV")->required();
  command.add_option("--json", settings->json_path, "Also write the result as JSON to FILE")
      ->check(OutputFile());
  AddReportOption(command, &settings->report_path);
  command.add_flag("--quiet", settings->quiet, "No progress line on stderr");
  AddFitOptions(command, settings);
}

void AddFitOptions(CLI::App& command, IdentifierSettings* settings) {
  PipelineOptions& p = settings->pipeline;
  const std::string ga = kGa.group;
  // Defined before every other GA setting: CLI11 applies options in the order they are
  // defined, so any of them given beside --preset overrides it.
  command
      .add_option_function<std::string>(
          "--preset",
          [settings](const std::string& preset) {
            const bool paper = preset == "paper";
            PipelineOptions& options = settings->pipeline;
            options.ga = paper ? GeneticAlgorithm::Paper() : GeneticAlgorithm::Options{};
            options.ga_scales = paper ? GeneticIdentifier::SearchScales::kLinear
                                      : GeneticIdentifier::SearchScales::kLayout;
          },
          "GA settings: frictune (default: 4 islands, ln vs genes, mutation steps\n"
          "over eight decades) or paper (section 3.3 exactly: one population, linear\n"
          "genes, uniform mutation steps over the range); other GA options override it")
      ->check(OneOf({"frictune", "paper"}))
      ->default_str("frictune")
      ->group(ga);
  command.add_option("--seed", p.ga.seed, "Random seed (GA and stochastic NLopt algorithms)")
      ->check(WholeNumber(0, kLargestUint64))
      ->capture_default_str();
  command.add_option("--add", settings->effects,
                     "Effects on top of the base model, EFFECT[:option=value][,EFFECT...],\n"
                     "e.g. quadratic-viscous,position-ripple:harmonics=3 ('frictune effects'\n"
                     "lists them); the data must have the columns they need")
      ->check([](const std::string& list) {
        try {
          FrictionModel{ParseEffectList(list)};  // an effect named twice, too
        } catch (const std::invalid_argument& error) {
          return std::string(error.what());
        }
        return std::string();
      });
  command.add_option("--bound", settings->bounds,
                     "Search bounds of one parameter, NAME=LOWER:UPPER (repeatable);\n"
                     "defaults scale with the data: Fc,Fs in [0, 2 max|torque|],\n"
                     "vs in [min|speed|/10, 2 max|speed|], sigma in [0, 2 max|torque|/max|speed|];\n"
                     "effects' bounds: 'frictune effects'");
  AddDriveOptions(command, &settings->drive);
  command.add_flag("--flip-sign", settings->csv.flip_sign,
                   "Negate the torque (or current) column: for drives that record the\n"
                   "opposite sign convention (negative torque at positive speed)");

  command.add_option("--population", p.ga.population, "GA population size M (paper: 300)")
      ->check(WholeNumber(2, 1000000))
      ->capture_default_str()
      ->group(ga);
  command.add_option("--generations", p.ga.generations, "GA generations T (paper: 10000)")
      ->check(WholeNumber(1, 100000000))
      ->capture_default_str()
      ->group(ga);
  command.add_option("--islands", p.ga.islands,
                     "Subpopulations that breed apart and exchange their best (1 = one\n"
                     "panmictic population)")
      ->check(WholeNumber(1, 1000))
      ->capture_default_str()
      ->group(ga);
  command.add_option("--migration", p.ga.migration_interval,
                     "Generations between migrations of the islands' best individuals")
      ->check(WholeNumber(1, 100000000))
      ->capture_default_str()
      ->group(ga);
  command.add_option("--crossover", p.ga.crossover_probability,
                     "Uniform crossover probability p_c (paper: 0.9)")
      ->check(Probability())
      ->capture_default_str()
      ->group(ga);
  command.add_option("--mutation-start", p.ga.mutation_start,
                     "Mutation probability p_m at the first generation (paper: 0.1)")
      ->check(Probability())
      ->capture_default_str()
      ->group(ga);
  command.add_option("--mutation-end", p.ga.mutation_end,
                     "Mutation probability p_m at the last generation (paper: 0.001)")
      ->check(Probability())
      ->capture_default_str()
      ->group(ga);
  command.add_option("--stall", p.ga.stall_generations,
                     "Stop when J_e has not improved in this many generations (0 = off)")
      ->check(WholeNumber(0, kLargestInt))
      ->capture_default_str()
      ->group(ga);
  command.add_option("--threads", p.ga.threads,
                     "Threads, one island each at most (0 = all cores); never changes the result")
      ->check(WholeNumber(0, kLargestInt))
      ->capture_default_str()
      ->group(ga);

  const std::string ceres = kCeres.group;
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
      ->check(NonNegative())
      ->capture_default_str()
      ->group(ceres);
  command.add_option("--max-iterations", p.ceres.max_iterations, "Ceres iteration limit")
      ->check(WholeNumber(1, kLargestInt))
      ->capture_default_str()
      ->group(ceres);
  command.add_option("--function-tolerance", p.ceres.function_tolerance,
                     "Ceres stops when |delta cost| / cost falls below this")
      ->check(Positive())
      ->capture_default_str()
      ->group(ceres);
  command.add_option("--gradient-tolerance", p.ceres.gradient_tolerance,
                     "Ceres stops when the max |projected gradient| falls below this")
      ->check(Positive())
      ->capture_default_str()
      ->group(ceres);
  command.add_option("--parameter-tolerance", p.ceres.parameter_tolerance,
                     "Ceres stops when the relative step falls below this")
      ->check(Positive())
      ->capture_default_str()
      ->group(ceres);

  const std::string nlopt = kNlopt.group;
  command.add_option("--local", p.nlopt.local_algorithm,
                     "Local algorithm inside G_MLSL* and AUGLAG*")
      ->capture_default_str()
      ->group(nlopt);
  command.add_option("--max-evaluations", p.nlopt.max_evaluations, "NLopt evaluation budget")
      ->check(WholeNumber(1, 2000000000))
      ->capture_default_str()
      ->group(nlopt);
  command.add_option("--xtol", p.nlopt.relative_x_tolerance, "NLopt relative x tolerance")
      ->check(NonNegative())
      ->capture_default_str()
      ->group(nlopt);
  command.add_option("--ftol", p.nlopt.relative_f_tolerance, "NLopt relative J_e tolerance")
      ->check(NonNegative())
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
                  const IdentifierSettings& settings) {
  try {
    for (const auto& method : methods) IdentificationPipeline pipeline(method, settings.pipeline);
  } catch (const std::invalid_argument& error) {
    throw CLI::ValidationError(option, error.what());
  }
  if (settings.effects.empty()) return;
  const std::string inapplicable =
      SeparableInapplicability(FrictionModel(ParseEffectList(settings.effects)));
  if (inapplicable.empty()) return;
  for (const auto& method : methods) {
    for (const auto& stage : Stages(method)) {
      if (stage == "separable") throw CLI::ValidationError(option, inapplicable);
    }
  }
}

void CheckOptionsApply(const CLI::App& command, const std::string& methods_option,
                       const std::vector<std::string>& methods, const IdentifierSettings& settings) {
  const GeneticAlgorithm::Options& ga = settings.pipeline.ga;
  // Each island breeds apart, and selection needs two parents in every one.
  if (AnyStage(methods, kGa) && ga.population / ga.islands < 2) {
    const bool islands_given = command.get_option("--islands")->count() > 0;
    throw CLI::ValidationError(
        "--population",
        "--population " + std::to_string(ga.population) + " is split over " +
            std::to_string(ga.islands) + " islands (--islands" +
            (islands_given ? "" : ", the default") + "), " +
            std::to_string(ga.population / ga.islands) +
            " per island, and the GA needs at least 2 per island: raise --population to " +
            std::to_string(2 * ga.islands) + " or more, or lower --islands (1 = one population)");
  }
  // The methods are checked before the warnings, which would be noise beside their error.
  CheckMethods(methods_option, methods, settings);
  for (const StageGroup& kind : {kGa, kCeres, kNlopt}) {
    if (AnyStage(methods, kind)) continue;
    for (const CLI::Option* option : command.get_options()) {
      if (option->get_group() == kind.group && option->count() > 0) {
        std::cerr << "warning: " << option->get_name() << " applies to " << kind.stage
                  << " stages, and " << JoinQuoted(methods) << " has none: ignored\n";
      }
    }
  }
  if (!MethodsUseSeed(methods) && command.get_option("--seed")->count() > 0) {
    std::cerr << "warning: --seed does not change " << JoinQuoted(methods)
              << " (deterministic): ignored\n";
  }
}

bool MethodsUseSeed(const std::vector<std::string>& methods) {
  for (const auto& method : methods) {
    for (const auto& stage : Stages(method)) {
      if (IsStage(stage, kGa)) return true;
      if (!IsStage(stage, kNlopt)) continue;
      for (const char* random : {"CRS", "ISRES", "ESCH", "MLSL", "STOGO_RAND"}) {
        if (stage.find(random) != std::string::npos) return true;
      }
    }
  }
  return false;
}

LoadedProblem LoadProblem(const IdentifierSettings& settings) {
  LoadedProblem problem = PrepareIdentifyInput(
      ReadTextFile(settings.data_path), settings.data_path, settings.drive, settings.csv,
      settings.effects.empty() ? std::vector<Effect>{} : ParseEffectList(settings.effects));
  PrintWarnings(problem.warnings);
  const ParameterLayout layout = problem.model.Layout(problem.scale);
  try {
    ApplyBoundAssignments(layout, settings.bounds, &problem.bounds);
  } catch (const std::invalid_argument& error) {
    const std::string what = error.what();
    throw UsageError(what.rfind("'", 0) == 0 ? "--bound " + what : "--bound: " + what);
  }
  return problem;
}

}  // namespace frictune::cli
