#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "frictune/fleet/fleet_table.h"
#include "frictune/fleet/manifest.h"
#include "frictune/report/output_file.h"

namespace frictune::cli {
namespace {

struct MergeOptions {
  std::string folder;
  std::string json_path;
  std::string csv_path;
  std::string manifest_path;
  DriftOptions drift;
  std::size_t list = 20;
};

int RunMerge(const MergeOptions& options) {
  std::vector<FleetRow> rows = ReadFleet(options.folder, options.drift);
  if (!options.manifest_path.empty()) {
    rows = MatchManifest(rows, ReadManifest(options.manifest_path));
  }
  std::cout << "frictune merge: " << options.folder
            << " (drift flagged at |z| >= " << options.drift.z_threshold
            << " and |change| >= " << 100.0 * options.drift.relative_threshold
            << " % of the reference)\n"
            << FormatFleetSummary(rows, options.list);
  if (!options.json_path.empty()) {
    WriteFileAtomically(options.json_path, FleetToJson(rows, options.drift).dump(2) + "\n");
  }
  if (!options.csv_path.empty()) WriteFileAtomically(options.csv_path, FormatFleetCsv(rows));
  return 0;
}

}  // namespace

void AddMergeCommand(CLI::App& app, Runner* runner) {
  auto options = std::make_shared<MergeOptions>();
  CLI::App* command = app.add_subcommand(
      "merge", "Merge the per-joint results of 'frictune batch' into one fleet table");
  command->footer(
      "One row per joint, the same whatever the sharding: flagged joints first, then failed\n"
      "ones, then the rest, each by joint id. Where a joint has a reference, each\n"
      "parameter's drift is its change, its relative change and z = change /\n"
      "sqrt(se^2 + se_ref^2) from the two fits' standard errors; a parameter is flagged\n"
      "when |z| and |change| / |reference| both reach their thresholds, a joint when any\n"
      "of its parameters is.\n"
      "\nExample:\n"
      "  frictune merge results --manifest fleet.csv --json fleet.json --csv fleet.csv");
  command->add_option("DIR", options->folder, "Folder written by frictune batch --out")->required();
  command->add_option("--json", options->json_path, "Write the fleet table as JSON to FILE")
      ->check(OutputFile());
  command->add_option("--csv", options->csv_path, "Write the fleet table as CSV to FILE")
      ->check(OutputFile());
  command->add_option("--manifest", options->manifest_path,
                      "One row per joint of this manifest: a joint without a result is a\n"
                      "failed row, as is a stale one (computed from another log, or from a log\n"
                      "or reference changed since); a result of a joint not in it is left out");
  command
      ->add_option("--drift-z", options->drift.z_threshold, "|z| at which a change is significant")
      ->check(NonNegative())
      ->capture_default_str();
  command
      ->add_option("--drift-relative", options->drift.relative_threshold,
                   "|change| / |reference| at which a change matters (0.10 = 10 %)")
      ->check(NonNegative())
      ->capture_default_str();
  command
      ->add_option("--list", options->list,
                   "Flagged and failed joints listed on the terminal, each (0 = all)")
      ->check(WholeNumber(0, kLargestUint64))
      ->capture_default_str();
  command->callback([options, runner] { *runner = [options] { return RunMerge(*options); }; });
}

}  // namespace frictune::cli
