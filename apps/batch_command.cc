#include <unistd.h>

#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "frictune/diagnose/diagnosis.h"
#include "frictune/fleet/batch.h"
#include "frictune/fleet/diagnose_joint.h"
#include "frictune/fleet/identify_joint.h"
#include "frictune/fleet/manifest.h"
#include "frictune/fleet/result_store.h"
#include "frictune/fleet/shard.h"
#include "frictune/identify/pipeline.h"
#include "identifier_options.h"
#include "model_option.h"

namespace frictune::cli {
namespace {

struct BatchCommandOptions {
  std::string manifest_path;
  std::string out;
  std::string shard = "0/1";
  std::string command = "identify";
  std::string method = "ga";
  int jobs = 0;
  IdentifierSettings settings;  // the fit options of identify (and the drive, for both)
  std::string model = "base";   // diagnose: the model diagnosed
  DiagnoseOptions diagnose;
  std::string canonical;        // the options that decide a result, as text
  Shard resolved_shard;
};

Shard ResolveShard(const std::string& text) {
  try {
    return text == "auto" ? ShardFromSlurm(ProcessEnvironment) : ParseShard(text);
  } catch (const std::invalid_argument& error) {
    throw CLI::ValidationError("--shard " + text, error.what());
  }
}

// Progress on stderr: one line overwritten on a terminal, else a line every 10 % (a
// Slurm job's log is a file).
class BatchReporter {
 public:
  BatchReporter(bool quiet, std::string label)
      : quiet_(quiet), terminal_(::isatty(STDERR_FILENO)), progress_(!quiet), label_(label) {}

  void operator()(const BatchProgress& p) {
    if (quiet_) return;
    const std::string text = label_ + ": " + std::to_string(p.finished) + "/" +
                             std::to_string(p.total) + " joints (" + std::to_string(p.skipped) +
                             " up to date, " + std::to_string(p.failed) + " failed)";
    if (terminal_) {
      progress_.Update(text);
      return;
    }
    const std::size_t tenth = p.total ? 10 * p.finished / p.total : 10;
    if (tenth > last_tenth_) {
      std::cerr << text << '\n';
      last_tenth_ = tenth;
    }
  }

 private:
  bool quiet_;
  bool terminal_;
  Progress progress_;
  std::string label_;
  std::size_t last_tenth_ = 0;
};

int RunBatchCommand(BatchCommandOptions options) {
  const Shard shard = options.resolved_shard;
  const Manifest manifest = ReadManifest(options.manifest_path);
  PrintWarnings(manifest.warnings);
  const ResultStore store(options.out);
  const bool diagnose = options.command == "diagnose";
  std::unique_ptr<IdentificationPipeline> pipeline;  // identify's; outlives the analysis
  JointAnalysis analysis;
  if (diagnose) {
    options.diagnose.structure.seed = options.settings.pipeline.ga.seed;
    // Joints run in parallel; a diagnosis's own threads would only compete for the cores.
    if (options.jobs != 1) options.diagnose.threads = 1;
    analysis = DiagnoseAnalysis(options.settings.drive, options.settings.csv,
                                ParseModel(options.model), options.diagnose);
  } else {
    PipelineOptions pipeline_options = options.settings.pipeline;
    pipeline_options.nlopt.seed = pipeline_options.ga.seed;
    // Joints run in parallel; a GA inside one joint would only compete for the same cores.
    if (options.jobs != 1) pipeline_options.ga.threads = 1;
    pipeline = std::make_unique<IdentificationPipeline>(options.method, pipeline_options);
    analysis = IdentifyAnalysis(*pipeline, options.settings.drive, options.settings.csv,
                                options.settings.effects.empty()
                                    ? std::vector<Effect>{}
                                    : ParseEffectList(options.settings.effects),
                                options.settings.bounds);
  }

  std::size_t in_shard = 0;
  for (std::size_t k = 0; k < manifest.entries.size(); ++k) in_shard += shard.Contains(k);
  std::cout << "frictune batch: " << manifest.source << ", shard " << shard.ToString() << ": "
            << in_shard << " of " << manifest.entries.size() << " joints; " << options.command
            << (diagnose ? " --model " + options.model : " --method " + options.method)
            << "; results in " << store.folder() << '\n'
            << std::flush;

  BatchReporter reporter(options.settings.quiet, "batch " + shard.ToString());
  BatchOptions batch;
  batch.command = options.command;
  batch.options = options.canonical;
  batch.shard = shard;
  batch.jobs = options.jobs;
  batch.progress = [&reporter](const BatchProgress& p) { reporter(p); };
  const BatchProgress done = RunBatch(manifest, analysis, store, batch);
  std::cout << done.total << " joints: " << done.computed << " computed (" << done.failed
            << " failed), " << done.skipped << " up to date\n";
  return 0;
}

}  // namespace

void AddBatchCommand(CLI::App& app, Runner* runner) {
  auto options = std::make_shared<BatchCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "batch", "Identify or diagnose every joint of a fleet manifest, resumably, in shards");
  command->footer(
      "MANIFEST.csv has one row per joint: 'joint' (an id, which names DIR/<joint>.json),\n"
      "'data' (its log, relative to the manifest) and optionally 'reference' (an identify\n"
      "JSON or a batch record of the same joint from an earlier date, for drift); any other\n"
      "column (robot, axis, date, ...) is carried into the results.\n"
      "Each joint's record is written whole as soon as it is done. A joint whose record\n"
      "exists for the same log and reference contents and the same options is skipped, so\n"
      "a killed run resumes where it stopped; a joint that fails gets an error record and\n"
      "the batch goes on. Joints run in parallel (--jobs); the GA's and diagnose's own\n"
      "threads are then 1, which changes no result. Then 'frictune merge DIR' makes the\n"
      "fleet table.\n"
      "--command identify (the default) fits each log as 'frictune identify' does, with\n"
      "--method, --add, --bound and the GA, Ceres and NLopt options; --command diagnose\n"
      "diagnoses each as 'frictune diagnose' does, with --model, --folds and --seed, and\n"
      "merge lists each joint's missing effect. The drive options and --flip-sign apply\n"
      "to both; an option of the other command is an error.\n"
      "\nExamples:\n"
      "  frictune batch fleet.csv --out results --method separable\n"
      "  frictune batch fleet.csv --out diagnosed --command diagnose --model +quadratic-viscous\n"
      "  frictune batch fleet.csv --out results --shard 2/8 --method ga+ceres --seed 3\n"
      "  frictune batch fleet.csv --out results --shard auto   (inside sbatch --array=0-7)");
  command->add_option("MANIFEST.csv", options->manifest_path, "Fleet manifest")
      ->required()
      ->configurable(false);
  command->add_option("--out", options->out, "Folder of the per-joint results")
      ->required()
      ->configurable(false);
  command
      ->add_option("--shard", options->shard,
                   "I/N: run the entries k with k mod N == I (0 <= I < N);\n"
                   "auto: I and N from the Slurm job array (SLURM_ARRAY_TASK_ID, _MIN,\n"
                   "_COUNT or _MAX)")
      ->capture_default_str()
      ->configurable(false);
  command
      ->add_option("--command", options->command,
                   "identify (fit each log) or diagnose (where the model fails, which\n"
                   "effect is missing)")
      ->check(OneOf({"identify", "diagnose"}))
      ->capture_default_str();
  // Options of one command only, refused with the other.
  std::vector<const CLI::Option*> identify_only = {
      command
          ->add_option("--method", options->method,
                       "ga | separable | ceres | nlopt:ALGORITHM | ga+ceres | ga+nlopt:ALGORITHM")
          ->capture_default_str()};
  const std::vector<const CLI::Option*> diagnose_only = {
      AddModelOption(*command, &options->model),
      command->add_option("--folds", options->diagnose.folds, "diagnose: cross-validation folds")
          ->check(WholeNumber(2, 50))
          ->capture_default_str()};
  command->add_option("--jobs", options->jobs, "Joints analysed at once (0 = every core)")
      ->check(WholeNumber(0, kLargestInt))
      ->capture_default_str()
      ->configurable(false);
  command->add_flag("--quiet", options->settings.quiet, "No progress on stderr")
      ->configurable(false);
  const std::size_t before_fit = command->get_options().size();
  AddFitOptions(*command, &options->settings);
  // What decides a fit is identify's, but for what reads the log and --seed (which seeds
  // diagnose's permutation tests).
  CLI::App drive_options;
  Drive drive;
  AddDriveOptions(drive_options, &drive);
  const std::vector<CLI::Option*> fit = command->get_options();
  for (std::size_t i = before_fit; i < fit.size(); ++i) {
    const std::string name = fit[i]->get_name();
    if (name != "--seed" && name != "--flip-sign" && !drive_options.get_option_no_throw(name)) {
      identify_only.push_back(fit[i]);
    }
  }
  command->get_option("--seed")->description(
      "Random seed: identify's GA and stochastic NLopt algorithms, diagnose's permutation tests");
  // The thread count of the GA never changes a result, so it is not part of the input.
  command->get_option("--threads")->configurable(false);
  command->callback([options, command, runner, identify_only, diagnose_only] {
    const bool diagnose = options->command == "diagnose";
    for (const CLI::Option* option : diagnose ? identify_only : diagnose_only) {
      if (option->count() > 0) {
        throw CLI::ValidationError(option->get_name(),
                                   std::string("applies to --command ") +
                                       (diagnose ? "identify" : "diagnose") + ", not to --command " +
                                       options->command);
      }
    }
    options->resolved_shard = ResolveShard(options->shard);
    CheckMethods("--method", {options->method}, options->settings);
    // A misspelt bound would otherwise fail every joint of the fleet, one record at a time.
    const FrictionModel model(options->settings.effects.empty()
                                  ? std::vector<Effect>{}
                                  : ParseEffectList(options->settings.effects));
    const ParameterLayout layout = model.Layout(DataScale{});
    for (const auto& assignment : options->settings.bounds) {
      try {
        ParameterBounds bounds = layout.DefaultBounds();
        layout.ApplyBound(assignment, &bounds);
      } catch (const std::invalid_argument& error) {
        throw CLI::ValidationError("--bound " + assignment, error.what());
      }
    }
    // The seed decides nothing of a deterministic method's result: a new --seed leaves
    // its records current.
    command->get_option("--seed")->configurable(diagnose || MethodsUseSeed({options->method}));
    options->canonical = command->config_to_str(/*default_also=*/true);
    *runner = [options] { return RunBatchCommand(*options); };
  });
}

}  // namespace frictune::cli
