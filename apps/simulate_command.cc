#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "command.h"
#include "frictune/report/fit_json.h"
#include "frictune/report/output_file.h"
#include "frictune/sim/config.h"
#include "frictune/sim/simulation.h"

namespace frictune::cli {
namespace {

struct SimulateOptions {
  std::string config_path;
  // Specific flags, each the short form of one configuration key, applied in order
  // after the file and before --set.
  std::vector<std::pair<std::string, std::string>> flags;
  std::vector<std::string> overrides;
  std::string json_path;
  std::string report_path;
  std::string csv_path;
};

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

void PrintMetrics(const SimulationConfig& config, const SimulationResult& result) {
  const Metrics& m = result.metrics;
  std::cout << "controller " << config.controller << ", payload " << config.plant.payload
            << " kg (controller assumes " << config.nominal_payload << " kg), J = "
            << Format("%.4g", result.inertia) << " kg*m^2, " << result.trajectory.size()
            << " samples\n";
  std::cout << "  convergence time (|e| <= " << config.metrics.tolerance << " rad)  "
            << (m.convergence_time ? Format("%.3f s", *m.convergence_time) : "not reached")
            << '\n'
            << "  IAE                  " << Format("%.6g rad*s", m.iae) << '\n'
            << "  ISE                  " << Format("%.6g rad^2*s", m.ise) << '\n'
            << "  ITAE                 " << Format("%.6g rad*s^2", m.itae) << '\n'
            << "  steady RMS error     " << Format("%.6g rad", m.steady_rms_error) << " (t >= "
            << config.metrics.steady_start << " s)\n"
            << "  max |current|        " << Format("%.4g A", m.max_abs_current) << " (limit "
            << config.control.current_limit << " A)\n"
            << "  chattering           " << Format("%.4g A/s", m.chattering) << '\n'
            << "  final U-hat          " << Format("%.4g rad/s^2", m.final_uncertainty_estimate)
            << '\n';
}

int RunSimulate(const SimulateOptions& options) {
  SimulationConfig config;
  if (!options.config_path.empty()) {
    ApplyConfigJson(ReadJsonFile(options.config_path), options.config_path, &config);
  }
  for (const auto& [key, value] : options.flags) ApplyConfigOverride(key + "=" + value, &config);
  for (const std::string& assignment : options.overrides) ApplyConfigOverride(assignment, &config);

  const SimulationResult result = Simulate(config);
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
      "Closed-loop simulation of the one-joint picking manipulator (gas-spring equilibrator,\n"
      "gravity, Stribeck friction, disturbance) under a sampled position controller, and its\n"
      "metrics. Settings: built-in defaults (data/picking_manipulator.json documents each),\n"
      "then --config, then the flags below, then --set KEY=VALUE.\n"
      "Example (the paper's Figure 7 scenario, 1.5 kg payload):\n"
      "  frictune simulate --controller anftsm --load 1.5 --csv fig7.csv --json fig7.json\n"
      "  frictune simulate --load 1.5 --report fig7.html");
  command->add_option("--config", options->config_path,
                      "Configuration JSON (same keys as data/picking_manipulator.json)")
      ->check(CLI::ExistingFile);
  auto flag = [command, options](const std::string& name, const std::string& key,
                                 const std::string& help) {
    return command->add_option_function<std::string>(
        name, [options, key](const std::string& value) { options->flags.emplace_back(key, value); },
        help + " (sets " + key + ")");
  };
  flag("--controller", "controller.kind", "anftsm | smc | tsm | ntsm | pid")
      ->check(CLI::IsMember(ControllerKinds()));
  flag("--load", "plant.payload", "True payload [kg]");
  flag("--nominal-load", "controller.nominal_payload", "Payload the controller assumes [kg]");
  flag("--friction", "friction.model", "Plant friction: paper-table2 | none | identify JSON");
  command
      ->add_option_function<std::string>(
          "--compensation",
          [options](const std::string& value) {
            options->flags.emplace_back("friction.compensation",
                                        value == "on" ? "model" : value);
          },
          "Friction compensation: on (the plant's model) | off | an identify JSON "
          "(sets friction.compensation)");
  flag("--reference", "reference.kind", "sinusoid | step | point-to-point")
      ->check(CLI::IsMember({"sinusoid", "step", "point-to-point"}));
  flag("--disturbance", "disturbance.kind", "none | step | sinusoid | noise | sum")
      ->check(CLI::IsMember({"none", "step", "sinusoid", "noise", "sum"}));
  command
      ->add_option_function<std::string>(
          "--switching",
          [options](const std::string& value) {
            for (const char* controller : {"anftsm", "smc", "tsm", "ntsm"}) {
              options->flags.emplace_back(std::string(controller) + ".switching", value);
            }
          },
          "sat | sgn for every sliding-mode controller (sets *.switching)")
      ->check(CLI::IsMember({"sat", "sgn"}));
  flag("--sensor", "sensor.kind", "exact | encoder (quantised, noisy, differentiated speed)")
      ->check(CLI::IsMember({"exact", "encoder"}));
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
                      "Write metrics, settings and the time series as JSON");
  AddReportOption(*command, &options->report_path);
  command->add_option("--csv", options->csv_path,
                      "Write the time series: t, x_d, x, e, s, current, u_hat, torques");
  command->callback([options, runner] { *runner = [options] { return RunSimulate(*options); }; });
}

}  // namespace frictune::cli
