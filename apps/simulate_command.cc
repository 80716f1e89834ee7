#include <cctype>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "command.h"
#include "frictune/friction/model_json.h"
#include "frictune/report/output_file.h"
#include "frictune/sim/config.h"
#include "frictune/sim/simulation.h"

namespace frictune::cli {
namespace {

// One configuration key set on the command line, and the option that set it.
struct CommandLineSetting {
  std::string option;  // "--load", "--set", ...
  std::string key;     // "plant.payload"
  std::string value;   // as typed
};

struct SimulateOptions {
  std::string config_path;
  // Specific flags, each the short form of one configuration key, applied in order
  // after the file and before --set.
  std::vector<CommandLineSetting> flags;
  std::vector<std::string> overrides;
  std::string json_path;
  std::string report_path;
  std::string csv_path;
};

// "0.00012 rad (t >= 5 s)", or why there is none.
std::string SteadyError(const Metrics& m, double steady_start) {
  const std::string start = Format("%g s", steady_start);
  return m.steady_rms_error ? Format("%.6g rad", *m.steady_rms_error) + " (t >= " + start + ")"
                            : "none: the run ends before t = " + start;
}

void PrintMetrics(const SimulationConfig& config, const SimulationResult& result) {
  const Metrics& m = result.metrics;
  std::cout << "controller " << config.controller << ", payload " << config.plant.payload
            << " kg (controller assumes " << config.nominal_payload << " kg), J = "
            << Format("%.4g", result.inertia) << " kg*m^2, " << result.trajectory.size()
            << " samples\n";
  if (!config.friction_unmodelled_effects.empty()) {
    std::cout << "plant friction " << config.friction_model << " with the unmodelled effects '"
              << config.friction_unmodelled_effects << "', compensation "
              << config.friction_compensation << '\n';
  }
  std::cout << "  convergence time (|e| <= " << config.metrics.tolerance << " rad)  "
            << (m.convergence_time ? Format("%.3f s", *m.convergence_time) : "not reached")
            << '\n'
            << "  IAE                  " << Format("%.6g rad*s", m.iae) << '\n'
            << "  ISE                  " << Format("%.6g rad^2*s", m.ise) << '\n'
            << "  ITAE                 " << Format("%.6g rad*s^2", m.itae) << '\n'
            << "  steady RMS error     " << SteadyError(m, config.metrics.steady_start) << '\n'
            << "  max |current|        " << Format("%.4g A", m.max_abs_current) << " (limit "
            << config.control.current_limit << " A)\n"
            << "  chattering           " << Format("%.4g A/s", m.chattering) << '\n'
            << "  final U-hat          " << Format("%.4g rad/s^2", m.final_uncertainty_estimate)
            << '\n';
}

std::string Describe(const CommandLineSetting& setting) {
  return setting.option == "--set" ? "--set '" + setting.key + "=" + setting.value + "'"
                                   : setting.option + " '" + setting.value + "'";
}

// The flags, then each --set, applied to the configuration. A value the configuration
// refuses is a usage error naming the option and the value.
std::vector<CommandLineSetting> ApplyCommandLine(const SimulateOptions& options,
                                                 SimulationConfig* config) {
  std::vector<CommandLineSetting> settings = options.flags;
  for (const std::string& assignment : options.overrides) {
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos) {
      throw UsageError("--set '" + assignment + "' must have the form KEY=VALUE");
    }
    settings.push_back({"--set", assignment.substr(0, equals), assignment.substr(equals + 1)});
  }
  for (const CommandLineSetting& setting : settings) {
    try {
      ApplyConfigOverride(setting.key + "=" + setting.value, config);
    } catch (const std::invalid_argument& error) {
      throw UsageError(Describe(setting) + ": " + error.what());
    }
  }
  return settings;
}

// Whether `message` names `key` as a whole word ("tsm.q must be < tsm.p" names tsm.p,
// not tsm.pp).
bool Names(const std::string& message, const std::string& key) {
  auto part_of_key = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
  };
  for (std::size_t at = message.find(key); at != std::string::npos;
       at = message.find(key, at + 1)) {
    const std::size_t end = at + key.size();
    if ((at == 0 || !part_of_key(message[at - 1])) &&
        (end == message.size() || !part_of_key(message[end]) ||
         (message[end] == '.' && (end + 1 == message.size() || message[end + 1] == ' ')))) {
      return true;
    }
  }
  return false;
}

// Runs `step` of a run (resolving the friction, simulating). The library names a bad
// setting by its key in the message: when the command line set a key it names, the
// error is a usage error; otherwise the value came from the configuration file (the
// defaults are valid), which is named.
template <typename Step>
auto NamingTheSource(const Step& step, const SimulationConfig& config,
                     const std::vector<CommandLineSetting>& settings,
                     const std::string& config_path) {
  try {
    return step();
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    for (auto setting = settings.rbegin(); setting != settings.rend(); ++setting) {
      if (Names(message, setting->key)) throw UsageError(Describe(*setting) + ": " + message);
    }
    SimulationConfig keys = config;
    for (const ConfigField& field : ConfigFields(keys)) {
      if (!config_path.empty() && Names(message, field.key)) {
        throw std::invalid_argument(config_path + ": " + message);
      }
    }
    throw;
  }
}

// Flags that the configuration makes irrelevant are warned about, not silently ignored.
void WarnInapplicable(const SimulationConfig& config,
                      const std::vector<CommandLineSetting>& settings) {
  auto given = [&settings](const std::string& option) {
    for (const auto& setting : settings) {
      if (setting.option == option) return true;
    }
    return false;
  };
  const bool noisy = config.disturbance.kind == "noise" || config.disturbance.kind == "sum" ||
                     config.sensor.kind == "encoder";
  if (given("--seed") && !noisy) {
    std::cerr << "warning: --seed changes only runs with noise (--disturbance noise or sum, "
                 "--sensor encoder): ignored\n";
  }
  if (given("--switching") && config.controller == "pid") {
    std::cerr << "warning: --switching applies to the sliding-mode controllers, not pid: "
                 "ignored\n";
  }
}

int RunSimulate(const SimulateOptions& options) {
  SimulationConfig config;
  if (!options.config_path.empty()) {
    ApplyConfigJson(ReadJsonFile(options.config_path), options.config_path, &config);
  }
  const std::vector<CommandLineSetting> settings = ApplyCommandLine(options, &config);
  WarnInapplicable(config, settings);
  NamingTheSource([&config] { ResolveFriction(&config); }, config, settings, options.config_path);
  PrintWarnings(config.plant_friction.model.notes);
  if (config.compensation_friction.enabled &&
      config.friction_compensation != "model" && config.friction_compensation != "on") {
    PrintWarnings(config.compensation_friction.model.notes);
  }
  const SimulationResult result = NamingTheSource(
      [&config] {
        // On a terminal, how far a long run has come; the line is gone when it ends.
        Progress progress(true);
        const std::string of = " of " + Format("%g", config.scenario.duration) + " s simulated";
        return Simulate(config, [&](double time) {
          progress.Update("simulate: " + Format("%.0f", time) + of);
        });
      },
      config, settings, options.config_path);
  if (!options.csv_path.empty()) {
    WriteFileAtomically(options.csv_path, FormatTrajectoryCsv(result.trajectory));
  }
  nlohmann::json json = SimulationResultToJson(config, result);
  json["trajectory"] = TrajectoryToJson(result.trajectory);
  WriteResult("simulate", options.config_path, json, options.json_path, options.report_path);
  PrintMetrics(config, result);
  return 0;
}

}  // namespace

void AddSimulateCommand(CLI::App& app, Runner* runner) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* command = app.add_subcommand(
      "simulate",
      "Simulate the picking manipulator in closed loop under a position controller");
  command->footer(
      "The one-joint picking manipulator (gas-spring equilibrator, gravity, Stribeck friction,\n"
      "disturbance) under a sampled position controller, and its metrics. Settings: built-in\n"
      "defaults (data/picking_manipulator.json documents each), then --config, then the flags\n"
      "above, then --set KEY=VALUE.\n"
      "\n"
      "Examples (the paper's Figure 7 scenario, 1.5 kg payload):\n"
      "  frictune simulate --controller anftsm --load 1.5 --csv fig7.csv --json fig7.json\n"
      "  frictune simulate --load 1.5 --report fig7.html");
  command->add_option("--config", options->config_path,
                      "Configuration JSON (same keys as data/picking_manipulator.json)")
      ->check(CLI::ExistingFile);
  auto flag = [command, options](const std::string& name, const std::string& key,
                                 const std::string& help) {
    return command->add_option_function<std::string>(
        name,
        [options, name, key](const std::string& value) {
          options->flags.push_back({name, key, value});
        },
        help + " (sets " + key + ")");
  };
  flag("--controller", "controller.kind", "anftsm | smc | tsm | ntsm | pid")
      ->check(OneOf(ControllerKinds()));
  flag("--load", "plant.payload", "True payload [kg]");
  flag("--nominal-load", "controller.nominal_payload", "Payload the controller assumes [kg]");
  flag("--friction", "friction.model",
       "Plant friction: paper-table2 | none | identify JSON (its model, effects included)");
  command
      ->add_option_function<std::string>(
          "--compensation",
          [options](const std::string& value) {
            options->flags.push_back({"--compensation", "friction.compensation", value});
          },
          "Friction compensation: on (the --friction model, without --unmodelled) | off | an "
          "identify JSON (sets friction.compensation)");
  flag("--unmodelled", "friction.unmodelled_effects",
       "Effects the plant's friction has beyond --friction, left out of the compensation:\n"
       "NAME[:key=value,...] as for generate --effect, several separated by ';', e.g.\n"
       "'position-ripple:harmonics=1,ripple_a1=0.5'; parameters not given take generate's\n"
       "default sizes for the commanded motion ('frictune effects' lists the effects)");
  flag("--reference", "reference.kind", "sinusoid | step | point-to-point")
      ->check(OneOf({"sinusoid", "step", "point-to-point"}));
  flag("--disturbance", "disturbance.kind", "none | step | sinusoid | noise | sum")
      ->check(OneOf({"none", "step", "sinusoid", "noise", "sum"}));
  command
      ->add_option_function<std::string>(
          "--switching",
          [options](const std::string& value) {
            for (const char* controller : {"anftsm", "smc", "tsm", "ntsm"}) {
              options->flags.push_back(
                  {"--switching", std::string(controller) + ".switching", value});
            }
          },
          "sat | sgn for every sliding-mode controller (sets *.switching)")
      ->check(OneOf({"sat", "sgn"}));
  flag("--sensor", "sensor.kind", "exact | encoder (quantised, noisy, differentiated speed)")
      ->check(OneOf({"exact", "encoder"}));
  flag("--duration", "scenario.duration", "Simulated time [s]");
  flag("--sample-time", "control.sample_time", "Controller period [s]");
  flag("--substeps", "control.substeps", "RK4 steps per period");
  flag("--current-limit", "drive.current_limit", "Drive current limit [A]");
  flag("--tolerance", "metrics.tolerance", "Error band of the convergence time [rad]");
  flag("--seed", "scenario.seed", "Seed of the disturbance and encoder noise");
  command->add_option("--set", options->overrides,
                      "KEY=VALUE for any configuration key, e.g. --set plant.arm_mass=1.4")
      ->allow_extra_args(false);
  command->add_option("--json", options->json_path,
                      "Write metrics, settings and the time series as JSON")
      ->check(OutputFile());
  AddReportOption(*command, &options->report_path);
  command->add_option("--csv", options->csv_path,
                      "Write the time series: t, x_d, x, e, s, current, u_hat, torques")
      ->check(OutputFile());
  command->callback([options, runner] { *runner = [options] { return RunSimulate(*options); }; });
}

}  // namespace frictune::cli
