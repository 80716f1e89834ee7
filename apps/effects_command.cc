#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "command.h"
#include "frictune/data/csv_reader.h"
#include "frictune/data/parse_number.h"
#include "frictune/friction/friction_model.h"
#include "frictune/identify/model_data.h"
#include "frictune/report/output_file.h"

namespace frictune::cli {
namespace {

struct EffectsOptions {
  std::string data_path;
  Drive drive;
  std::string json_path;
};

// The scale the listed bounds are for: the data's, or unit sizes that show the rule.
DataScale UnitScale() {
  DataScale scale;
  scale.torque = 1.0;
  scale.min_speed = 0.01;
  scale.max_speed = 1.0;
  scale.temperature_span = 1.0;
  scale.max_load = 1.0;
  scale.max_acceleration = 1.0;
  scale.position_span = 1.0;
  return scale;
}

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

// The parameters an effect adds to the base model, with their default bounds at `scale`.
std::vector<ParameterSpec> EffectParameters(const EffectInfo& info, const DataScale& scale) {
  Effect effect;
  effect.kind = info.kind;
  const std::vector<ParameterSpec> specs = FrictionModel({effect}).Layout(scale).specs();
  return {specs.begin() + StribeckParameters::kSize, specs.end()};
}

int RunEffects(const EffectsOptions& options) {
  DataScale scale = UnitScale();
  std::string scale_text =
      "bounds shown for a unit scale (max |torque| tau = 1 N*m, max |speed| = 1 rad/s, span of\n"
      "temperature, payload, acceleration and position 1); they scale with the data's sizes";
  if (!options.data_path.empty()) {
    std::vector<std::string> warnings;
    const Measurements data = ReadMeasurementsCsv(options.data_path, options.drive, &warnings);
    PrintWarnings(warnings);
    scale = ScaleOf(data);
    scale_text = "bounds shown for " + options.data_path;
  }
  std::cout << "frictune effects: the physical effects a model can add to the base Stribeck\n"
               "model of eq. (25) (identify --add, generate --effect; docs/effects.md)\n"
            << scale_text << "\n";
  nlohmann::json list = nlohmann::json::array();
  for (const EffectInfo& info : EffectLibrary()) {
    const std::vector<std::string>& columns = info.columns;
    std::cout << "\n" << info.name << ": " << info.physics << "\n"
              << "  term:       " << info.equation << "\n"
              << "  columns:    " << (columns.empty() ? "speed only" : JoinText(columns, ", ")) << "\n"
              << "  options:    " << (info.options.empty() ? "none" : info.options) << "\n"
              << "  reference:  " << info.reference << "\n";
    nlohmann::json parameters = nlohmann::json::array();
    for (const ParameterSpec& spec : EffectParameters(info, scale)) {
      std::cout << "  " << spec.name << " [" << spec.unit << "]  " << spec.meaning << "; bounds ["
                << Number(spec.lower) << ", " << Number(spec.upper) << "]"
                << (spec.scale == SearchScale::kLog ? " (log scale)" : "")
                << (spec.linear ? "" : ", non-linear") << "\n";
      parameters.push_back({{"name", spec.name},
                            {"unit", spec.unit},
                            {"meaning", spec.meaning},
                            {"lower", spec.lower},
                            {"upper", spec.upper},
                            {"linear", spec.linear},
                            {"log_scale", spec.scale == SearchScale::kLog},
                            {"needs_variation_of", spec.needs_variation_of}});
    }
    list.push_back({{"name", info.name},
                    {"physics", info.physics},
                    {"equation", info.equation},
                    {"columns", columns},
                    {"options", info.options},
                    {"reference", info.reference},
                    {"parameters", parameters}});
  }
  if (!options.json_path.empty()) {
    WriteFileAtomically(options.json_path, nlohmann::json{{"effects", list}}.dump(2) + "\n");
  }
  return 0;
}

}  // namespace

void AddEffectsCommand(CLI::App& app, Runner* runner) {
  auto options = std::make_shared<EffectsOptions>();
  CLI::App* command = app.add_subcommand(
      "effects", "List the friction effects a model can add: parameters, columns, physics");
  command->footer(
      "Each effect adds parameters to the base model's eight (eq. (27)); a column 'a|b'\n"
      "means either. The default search box of each parameter scales with the data; give\n"
      "--data to see the box for a file. Position-ripple shows its default 2 harmonics.\n\n"
      "Examples:\n  frictune effects\n  frictune effects --data log.csv --json effects.json");
  command->add_option("--data", options->data_path, "Show the default bounds for this CSV")
      ->check(CLI::ExistingFile);
  AddDriveOptions(*command, &options->drive);
  command->add_option("--json", options->json_path, "Also write the list as JSON")
      ->check(OutputFile());
  command->callback([options, runner] { *runner = [options] { return RunEffects(*options); }; });
}

}  // namespace frictune::cli
