#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "command.h"
#include "frictune/data/csv_reader.h"
#include "frictune/data/speed_sweep.h"
#include "frictune/friction/model_json.h"
#include "frictune/friction/synthetic.h"
#include "frictune/report/output_file.h"

namespace frictune::cli {
namespace {

struct GenerateOptions {
  std::string params_path;
  std::string preset;
  double noise_sd = 0.0;
  std::string speeds = "log:0.02:5:50";
  std::uint64_t seed = 1;
  std::string output_path;
  std::string column = "torque";
  Drive drive;
  std::string json_path;
};

int RunGenerate(const GenerateOptions& options) {
  const ParameterizedModel truth =
      options.params_path.empty()
          ? PaperTable2Model()
          : ParameterizedModelFromJson(ReadJsonFile(options.params_path), options.params_path);
  PrintWarnings(truth.notes);
  SyntheticMotion motion;
  motion.speeds = ParseSpeedSweep(options.speeds);
  Measurements data = GenerateMeasurements(truth, motion, options.noise_sd, options.seed);
  std::vector<std::string> comments;
  comments.push_back("synthetic constant-speed sweep made by frictune generate");
  const std::vector<std::string> names = truth.model.ParameterNames();
  std::ostringstream origin;
  origin << "model: " << truth.model.Description() << "; parameters: "
         << (options.params_path.empty() ? "preset paper-table2" : options.params_path);
  for (std::size_t i = 0; i < names.size(); ++i) {
    origin << (i ? ", " : " (") << names[i] << " = " << truth.params[i];
  }
  comments.push_back(origin.str() + ")");
  // Without noise the seed changes nothing, so it is not recorded.
  const bool noisy = options.noise_sd > 0.0;
  std::ostringstream settings;
  settings << "speeds " << options.speeds << ", torque noise sd " << options.noise_sd << " N*m";
  if (noisy) settings << ", seed " << options.seed;
  if (options.column == "current") {
    options.drive.Validate();
    const double per_ampere = options.drive.TorquePerAmpere();
    for (double& value : data.torque) value /= per_ampere;
    settings << "; column current = torque / (i1*eta1*kT) with i1 = " << options.drive.gear_ratio
             << ", eta1 = " << options.drive.efficiency
             << ", kT = " << options.drive.torque_constant << " N*m/A";
  }
  comments.push_back(settings.str());
  WriteFileAtomically(options.output_path,
                      FormatMeasurementsCsv(data, comments, options.column));
  std::cout << "wrote " << data.size() << " rows to " << options.output_path << '\n';
  if (!options.json_path.empty()) {
    nlohmann::json params_json;
    for (std::size_t i = 0; i < names.size(); ++i) params_json[names[i]] = truth.params[i];
    nlohmann::json json = {{"output", options.output_path},
                           {"rows", data.size()},
                           {"model", ModelToJson(truth.model)},
                           {"params", params_json},
                           {"noise", options.noise_sd},
                           {"speeds", options.speeds},
                           {"column", options.column}};
    if (noisy) json["seed"] = options.seed;
    WriteFileAtomically(options.json_path, json.dump(2) + "\n");
  }
  return 0;
}

}  // namespace

void AddGenerateCommand(CLI::App& app, Runner* runner) {
  auto options = std::make_shared<GenerateOptions>();
  CLI::App* command = app.add_subcommand(
      "generate", "Make a synthetic constant-speed sweep from known Stribeck parameters");
  command->footer(
      "Synthetic data tests an identifier against the truth: torque = T_f(speed) of\n"
      "eq. (25) plus seeded Gaussian noise.\n\n"
      "Example:\n  frictune generate --preset paper-table2 --noise 0.02 --seed 7 -o sweep.csv");
  auto* params = command->add_option("--params", options->params_path,
                                     "Parameters: identify JSON (its 'params') or an object "
                                     "of the eight names");
  command->add_option("--preset", options->preset, "Named parameter set (default paper-table2)")
      ->check(CLI::IsMember({"paper-table2"}))
      ->excludes(params);
  command->add_option("--noise", options->noise_sd, "Gaussian torque noise sd [N*m]")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--speeds", options->speeds,
                      "log:MIN:MAX:N or lin:MIN:MAX:N (N magnitudes and their negatives),\n"
                      "or a comma list of speeds [rad/s]")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            try {
              ParseSpeedSweep(text);
            } catch (const std::invalid_argument& error) {
              return error.what();
            }
            return "";
          },
          ""))
      ->capture_default_str();
  command->add_option("--seed", options->seed, "Noise seed")->capture_default_str();
  command->add_option("--column", options->column,
                      "Write 'torque' [N*m] or motor 'current' [A] through the drive")
      ->check(CLI::IsMember({"torque", "current"}))
      ->capture_default_str();
  AddDriveOptions(*command, &options->drive);
  command->add_option("-o,--output", options->output_path, "Output CSV")->required();
  command->add_option("--json", options->json_path,
                      "Also write what was generated (parameters, speeds, noise, seed) as JSON");
  command->callback([command, options, runner] {
    if (command->get_option("--seed")->count() > 0 && options->noise_sd == 0.0) {
      std::cerr << "warning: --seed changes only noisy sweeps (--noise > 0): ignored\n";
    }
    if (options->column != "current") {
      for (const char* drive : {"--gear-ratio", "--efficiency", "--torque-constant"}) {
        if (command->get_option(drive)->count() > 0) {
          std::cerr << "warning: " << drive << " applies to --column current: ignored\n";
        }
      }
    }
    *runner = [options] { return RunGenerate(*options); };
  });
}

}  // namespace frictune::cli
