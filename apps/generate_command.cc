#include <algorithm>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "command.h"
#include "frictune/data/csv_reader.h"
#include "frictune/data/parse_number.h"
#include "frictune/data/speed_sweep.h"
#include "frictune/friction/effects/temperature.h"
#include "frictune/friction/model_json.h"
#include "frictune/friction/synthetic.h"
#include "frictune/report/output_file.h"

namespace frictune::cli {
namespace {

struct GenerateOptions {
  std::string params_path;
  std::string preset;
  std::vector<std::string> effects;
  std::string motion = "sweep";
  SyntheticMotion settings;
  std::string speeds = "log:0.02:5:50";
  std::string temperature;
  std::string loads;
  std::string columns;
  double noise_sd = 0.0;
  std::uint64_t seed = 1;
  std::string output_path;
  std::string column = "torque";
  Drive drive;
  std::string json_path;
};

// "a,b,c" -> the comma-separated items. The parsers below throw std::invalid_argument,
// which the option's validator reports as a usage error naming the option.
std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> items;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = text.find(',', begin);
    items.push_back(text.substr(begin, end - begin));
    if (items.back().empty()) {
      throw std::invalid_argument("'" + text + "' has an empty entry");
    }
    if (end == std::string::npos) return items;
    begin = end + 1;
  }
}

double NumberOf(const std::string& whole, const std::string& text) {
  double value = 0.0;
  if (ParseNumber(text, &value) != NumberParse::kOk) {
    throw std::invalid_argument("'" + text + "' in '" + whole + "' is not a number");
  }
  return value;
}

// --temperature FROM:TO (a linear ramp over the log) or T (constant) [degC].
void ParseTemperature(const std::string& text, SyntheticMotion* motion) {
  const auto colon = text.find(':');
  motion->temperature_start = NumberOf(text, text.substr(0, colon));
  motion->temperature_end = colon == std::string::npos
                                ? motion->temperature_start
                                : NumberOf(text, text.substr(colon + 1));
  for (const double temperature : {motion->temperature_start, motion->temperature_end}) {
    if (temperature <= effects::Temperature::kAbsoluteZero) {
      throw std::invalid_argument("'" + text +
                                  "': temperatures are in degC, above absolute zero (" +
                                  effects::Temperature::AbsoluteZeroText() + ")");
    }
  }
}

std::vector<double> ParseLoads(const std::string& text) {
  std::vector<double> loads;
  for (const std::string& item : SplitList(text)) {
    loads.push_back(NumberOf(text, item));
    if (loads.back() < 0.0) {
      throw std::invalid_argument("payload " + item + " in '" + text + "' is negative");
    }
  }
  return loads;
}

std::vector<std::string> ParseColumns(const std::string& text) {
  std::vector<std::string> columns = SplitList(text);
  CheckSyntheticColumns(columns);
  return columns;
}

// A validator that runs a library parser and reports its message as a usage error.
template <typename Parse>
CLI::Validator Checked(const std::string& what, Parse parse) {
  return CLI::Validator(
      [parse](std::string& text) {
        try {
          parse(text);
        } catch (const std::exception& error) {
          return std::string(error.what());
        }
        return std::string();
      },
      what);
}

// The model's parameters that need a signal the generated data hold constant. The
// acceleration, when only time is written, is the motion's: zero throughout a sweep.
std::vector<std::string> UndeterminedWarnings(const ParameterizedModel& truth,
                                              const Measurements& data, const MotionSizes& sizes) {
  std::vector<std::string> warnings;
  const ParameterLayout layout = truth.model.Layout(DataScale{});
  std::vector<std::string> reported;
  for (const ParameterSpec& spec : layout.specs()) {
    const std::string& signal = spec.needs_variation_of;
    if (signal.empty() || std::count(reported.begin(), reported.end(), signal)) continue;
    const auto found = data.signals.find(signal);
    bool constant = signal == "acceleration" && sizes.max_acceleration == 0.0;
    if (found != data.signals.end() && !found->second.empty()) {
      const auto [low, high] = std::minmax_element(found->second.begin(), found->second.end());
      constant = *low == *high;
    }
    if (!constant) continue;
    reported.push_back(signal);
    warnings.push_back(signal + " is constant in the generated data, so an identifier cannot " +
                       "determine the parameters that need it to vary (e.g. " + spec.name + ")" +
                       (signal == "acceleration"
                            ? ", and they add nothing to its torque; a time-ordered motion "
                              "(--motion segments, sinusoid or reversals) accelerates"
                            : ""));
  }
  return warnings;
}

int RunGenerate(GenerateOptions options) {
  ParameterizedModel base =
      options.params_path.empty()
          ? PaperTable2Model()
          : ParameterizedModelFromJson(ReadJsonFile(options.params_path), options.params_path);
  PrintWarnings(base.notes);
  SyntheticMotion& motion = options.settings;
  motion.kind = ParseMotionKind(options.motion);
  if (motion.kind == SyntheticMotion::Kind::kSweep ||
      motion.kind == SyntheticMotion::Kind::kSegments) {
    motion.speeds = ParseSpeedSweep(options.speeds);
  }
  if (!options.temperature.empty()) ParseTemperature(options.temperature, &motion);
  if (!options.loads.empty()) motion.loads = ParseLoads(options.loads);
  if (!options.columns.empty()) {
    motion.columns = ParseColumns(options.columns);
  } else {
    // Without --columns: the signals the settings make vary.
    if (motion.kind != SyntheticMotion::Kind::kSweep) motion.columns.push_back("time");
    if (!options.temperature.empty()) motion.columns.push_back("temperature");
    if (!options.loads.empty()) motion.columns.push_back("load");
  }
  std::vector<HiddenEffect> hidden;
  for (const std::string& effect : options.effects) hidden.push_back(ParseHiddenEffect(effect));
  const MotionSizes sizes = SizesOf(motion);
  const ParameterizedModel truth = WithHiddenEffects(base, hidden, sizes);
  Measurements data = GenerateMeasurements(truth, motion, options.noise_sd, options.seed);
  PrintWarnings(UndeterminedWarnings(truth, data, sizes));

  std::vector<std::string> comments;
  comments.push_back("synthetic " + options.motion + " made by frictune generate");
  const std::vector<std::string> names = truth.model.ParameterNames();
  std::ostringstream origin;
  origin << "model: " << truth.model.Description() << "; parameters: "
         << (options.params_path.empty() ? "preset paper-table2" : options.params_path)
         << (hidden.empty() ? "" : " with hidden effects");
  for (std::size_t i = 0; i < names.size(); ++i) {
    origin << (i ? ", " : " (") << names[i] << " = " << truth.params[i];
  }
  comments.push_back(origin.str() + ")");
  // Without noise the seed changes nothing, so it is not recorded.
  const bool noisy = options.noise_sd > 0.0;
  std::ostringstream settings;
  if (!motion.speeds.empty()) settings << "speeds " << options.speeds << ", ";
  settings << "torque noise sd " << options.noise_sd << " N*m";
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
  std::cout << "wrote " << data.size() << " rows to " << options.output_path << " (model "
            << truth.model.Description() << ")\n";
  if (!options.json_path.empty()) {
    nlohmann::json params_json;
    for (std::size_t i = 0; i < names.size(); ++i) params_json[names[i]] = truth.params[i];
    nlohmann::json motion_json = {{"kind", options.motion},
                                  {"sample_time", motion.sample_time},
                                  {"start_position", motion.start_position},
                                  {"temperature", {motion.temperature_start, motion.temperature_end}},
                                  {"loads", motion.loads},
                                  {"repeats", motion.repeats}};
    if (motion.speeds.empty()) {
      motion_json["duration"] = motion.duration;
      motion_json["peak_speed"] = motion.peak_speed;
      motion_json["frequency"] = motion.frequency;
    } else {
      motion_json["speeds"] = options.speeds;
      motion_json["samples_per_speed"] = motion.samples_per_speed;
      if (motion.kind == SyntheticMotion::Kind::kSegments) motion_json["ramp_time"] = motion.ramp_time;
    }
    nlohmann::json json = {{"output", options.output_path},
                                 {"rows", data.size()},
                                 {"params", params_json},
                                 {"noise", options.noise_sd},
                                 {"motion", motion_json},
                                 {"column", options.column}};
    WriteModelJson(truth.model, &json);
    if (noisy) json["seed"] = options.seed;
    WriteFileAtomically(options.json_path, json.dump(2) + "\n");
  }
  return 0;
}

}  // namespace

void AddGenerateCommand(CLI::App& app, Runner* runner) {
  auto options = std::make_shared<GenerateOptions>();
  CLI::App* command = app.add_subcommand(
      "generate", "Make synthetic measurements from a known friction model, effects included");
  command->footer(
      "Synthetic data test an identifier against the truth: torque = T_f of the model at\n"
      "every sample plus seeded Gaussian noise. The model is the base model of eq. (25)\n"
      "(paper-table2, or --params) with any effects hidden by --effect; an effect's\n"
      "parameters not given take the sizes a real drive would show, scaled to the base\n"
      "parameters and the motion ('frictune effects' lists names, parameters, options).\n"
      "Motions: sweep (constant speeds, the paper's experiment), segments (the same speeds\n"
      "joined by ramps, from rest and back to rest, a time-ordered log), sinusoid and\n"
      "reversals (a slow triangle wave); the passes of --loads and --repeats follow one\n"
      "another without a jump in speed.\n"
      "Columns written: speed, torque, the columns the effects need and --columns; without\n"
      "--columns also time (any motion but sweep), temperature (--temperature) and load\n"
      "(--loads).\n\n"
      "Examples:\n  frictune generate --preset paper-table2 --noise 0.02 --seed 7 -o sweep.csv\n"
      "  frictune generate --effect position-ripple:harmonics=3 --effect quadratic-viscous \\\n"
      "      --speeds log:0.05:2:20 --samples-per-speed 200 --noise 0.02 -o ripple.csv\n"
      "  frictune generate --effect lugre --motion reversals --duration 4 --peak-speed 0.5 \\\n"
      "      --noise 0.01 -o reversals.csv\n"
      "  frictune generate --effect temperature:kv_temp=-0.02 --temperature 20:60 \\\n"
      "      --repeats 3 -o warm-up.csv");
  auto* params = command->add_option(
      "--params", options->params_path,
      "Model and parameters: identify JSON (its 'model' and 'params') or an object of\n"
      "parameter names; its effects are kept");
  command->add_option("--preset", options->preset, "Named parameter set (default paper-table2)")
      ->check(OneOf({"paper-table2"}))
      ->excludes(params);
  command
      ->add_option("--effect", options->effects,
                   "Hide an effect: NAME[:key=value,...], keys its parameters or options\n"
                   "(e.g. position-ripple:harmonics=3,ripple_a1=0.2); repeatable")
      ->check(Checked("EFFECT", [](const std::string& text) { ParseHiddenEffect(text); }));
  command->add_option("--motion", options->motion, "sweep | segments | sinusoid | reversals")
      ->check(OneOf({"sweep", "segments", "sinusoid", "reversals"}))
      ->capture_default_str();
  const std::string motion = "Motion";
  auto* speeds =
      command
          ->add_option("--speeds", options->speeds,
                       "sweep, segments: log:MIN:MAX:N or lin:MIN:MAX:N (N magnitudes and\n"
                       "their negatives), or a comma list of speeds [rad/s]")
          ->check(Checked("SPEEDS", [](const std::string& text) { ParseSpeedSweep(text); }))
          ->capture_default_str()
          ->group(motion);
  auto* samples = command
                      ->add_option("--samples-per-speed", options->settings.samples_per_speed,
                                   "sweep, segments: samples at each speed")
                      ->check(WholeNumber(1, kLargestInt))
                      ->capture_default_str()
                      ->group(motion);
  command->add_option("--sample-time", options->settings.sample_time, "Time between samples [s]")
      ->check(Positive())
      ->capture_default_str()
      ->group(motion);
  auto* ramp = command
                   ->add_option("--ramp-time", options->settings.ramp_time,
                                "segments: ramp between speeds [s]")
                   ->check(NonNegative())
                   ->capture_default_str()
                   ->group(motion);
  auto* duration = command
                       ->add_option("--duration", options->settings.duration,
                                    "sinusoid, reversals: length of the log [s]")
                       ->check(Positive())
                       ->capture_default_str()
                       ->group(motion);
  auto* peak = command
                   ->add_option("--peak-speed", options->settings.peak_speed,
                                "sinusoid, reversals: speed amplitude [rad/s]")
                   ->check(Positive())
                   ->capture_default_str()
                   ->group(motion);
  auto* frequency = command
                        ->add_option("--frequency", options->settings.frequency,
                                     "sinusoid, reversals: cycles per second [Hz]")
                        ->check(Positive())
                        ->capture_default_str()
                        ->group(motion);
  command->add_option("--start-position", options->settings.start_position,
                      "Joint angle at the first sample [rad]")
      ->capture_default_str()
      ->group(motion);
  command
      ->add_option("--temperature", options->temperature,
                   "FROM:TO, a linear warm-up over the log, or one temperature [degC]\n"
                   "(default 25)")
      ->check(Checked("FROM:TO",
                      [](const std::string& text) {
                        SyntheticMotion motion;
                        ParseTemperature(text, &motion);
                      }))
      ->group(motion);
  command
      ->add_option("--loads", options->loads,
                   "m1,m2,...: payloads [kg]; the motion is repeated once per payload")
      ->check(Checked("LIST", [](const std::string& text) { ParseLoads(text); }))
      ->group(motion);
  command
      ->add_option("--repeats", options->settings.repeats,
                   "Passes of the motion at each payload; with --temperature, every speed\n"
                   "is then seen at several temperatures")
      ->check(WholeNumber(1, kLargestInt))
      ->capture_default_str()
      ->group(motion);
  command
      ->add_option("--columns", options->columns,
                   "Columns beside speed and torque: any of time, position, temperature,\n"
                   "load, acceleration (the effects' columns are always written)")
      ->check(Checked("LIST", [](const std::string& text) { ParseColumns(text); }))
      ->group(motion);
  command->add_option("--noise", options->noise_sd, "Gaussian torque noise sd [N*m]")
      ->check(NonNegative())
      ->capture_default_str();
  command->add_option("--seed", options->seed, "Noise seed")
      ->check(WholeNumber(0, kLargestUint64))
      ->capture_default_str();
  command->add_option("--column", options->column,
                      "Write 'torque' [N*m] or motor 'current' [A] through the drive")
      ->check(OneOf({"torque", "current"}))
      ->capture_default_str();
  AddDriveOptions(*command, &options->drive);
  command->add_option("-o,--output", options->output_path, "Output CSV")
      ->required()
      ->check(OutputFile());
  command->add_option("--json", options->json_path,
                      "Also write what was generated (model, parameters, motion, noise, seed)")
      ->check(OutputFile());
  command->callback([command, options, runner, speeds, samples, ramp, duration, peak, frequency] {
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
    // A motion setting the chosen motion does not read is a mistake, not a no-op.
    const SyntheticMotion::Kind kind = ParseMotionKind(options->motion);
    const bool stepped =
        kind == SyntheticMotion::Kind::kSweep || kind == SyntheticMotion::Kind::kSegments;
    for (CLI::Option* option : {speeds, samples, ramp, duration, peak, frequency}) {
      const bool reads = option == ramp ? kind == SyntheticMotion::Kind::kSegments
                         : option == speeds || option == samples ? stepped
                                                                 : !stepped;
      if (option->count() > 0 && !reads) {
        throw CLI::ValidationError(option->get_name(), "'" + option->as<std::string>() +
                                                           "' does not apply to --motion " +
                                                           options->motion);
      }
    }
    // Effects that cannot make one model (one named twice), and values a model cannot be
    // evaluated with (a ripple of period 0), are usage errors too.
    try {
      std::vector<HiddenEffect> hidden;
      std::vector<Effect> effects;
      for (const std::string& effect : options->effects) {
        hidden.push_back(ParseHiddenEffect(effect));
        effects.push_back(hidden.back().effect);
      }
      const ParameterLayout layout = FrictionModel(effects).Layout(DataScale{});
      for (const HiddenEffect& item : hidden) {
        for (const auto& [name, value] : item.values) CheckValue(layout[layout.IndexOf(name)], value);
      }
    } catch (const std::invalid_argument& error) {
      throw CLI::ValidationError("--effect", error.what());
    }
    *runner = [options] { return RunGenerate(*options); };
  });
}

}  // namespace frictune::cli
