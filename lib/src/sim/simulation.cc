#include "frictune/sim/simulation.h"

#include <unistd.h>

#include <sstream>
#include <stdexcept>

#include "frictune/control/anftsm.h"
#include "frictune/control/nonsingular_terminal_sliding_mode.h"
#include "frictune/control/pid.h"
#include "frictune/control/sliding_mode.h"
#include "frictune/control/terminal_sliding_mode.h"
#include "frictune/sim/encoder.h"
#include "frictune/sim/simulator.h"
#include "frictune/validation.h"

namespace frictune {

const std::vector<std::string>& ControllerKinds() {
  static const std::vector<std::string> kinds = {"anftsm", "smc", "tsm", "ntsm", "pid"};
  return kinds;
}

namespace {

// The configuration with its friction resolved: as kept, or resolved now.
const SimulationConfig& Resolved(const SimulationConfig& config, SimulationConfig* copy) {
  if (config.friction_resolved) return config;
  *copy = config;
  ResolveFriction(copy);
  return *copy;
}

}  // namespace

Manipulator MakePlant(const SimulationConfig& config) {
  SimulationConfig copy;
  const SimulationConfig& c = Resolved(config, &copy);
  return Manipulator(c.plant, c.drive, c.equilibrator, c.plant_friction);
}

NominalModel MakeNominalModel(const SimulationConfig& config) {
  SimulationConfig copy;
  const SimulationConfig& c = Resolved(config, &copy);
  ManipulatorParameters nominal = c.plant;
  RequireAtLeast("controller.nominal_payload", c.nominal_payload, 0.0);
  nominal.payload = c.nominal_payload;
  return NominalModel(Manipulator(nominal, c.drive, c.equilibrator, c.compensation_friction),
                      c.control.current_limit);
}

std::unique_ptr<Controller> MakeController(const SimulationConfig& config,
                                           const NominalModel& model) {
  const std::string& kind = config.controller;
  const double ts = config.control.sample_time;
  if (kind == "anftsm") return std::make_unique<AnftsmController>(config.anftsm, model, ts);
  if (kind == "smc") return std::make_unique<SlidingModeController>(config.smc, model);
  if (kind == "tsm") return std::make_unique<TerminalSlidingModeController>(config.tsm, model);
  if (kind == "ntsm") {
    return std::make_unique<NonsingularTerminalSlidingModeController>(config.ntsm, model);
  }
  if (kind == "pid") return std::make_unique<PidController>(config.pid, model, ts);
  throw std::invalid_argument("controller.kind must be one of anftsm, smc, tsm, ntsm, pid, "
                              "while '" + kind + "' was given");
}

namespace {

// Builds the closed loop of `given` and runs it into `sink`; sets the two inertias.
void RunClosedLoop(const SimulationConfig& given, const Simulator::SampleSink& sink,
                   double* inertia, double* nominal_inertia) {
  SimulationConfig copy;
  const SimulationConfig& config = Resolved(given, &copy);
  const Manipulator plant = MakePlant(config);
  const NominalModel nominal = MakeNominalModel(config);
  const std::unique_ptr<Controller> controller = MakeController(config, nominal);
  const Disturbance disturbance(config.disturbance, config.scenario.seed);
  const Simulator simulator(plant, disturbance, config.reference, config.control);
  // A different stream from the disturbance's, so turning one on does not change the other.
  Encoder encoder(config.sensor, config.control.sample_time, config.scenario.seed + 1);
  RequireFinite("scenario.initial_angle", config.scenario.initial_angle);
  RequireFinite("scenario.initial_speed", config.scenario.initial_speed);
  simulator.Stream(*controller, encoder,
                   {config.scenario.initial_angle, config.scenario.initial_speed},
                   config.scenario.duration, sink);
  if (inertia) *inertia = plant.Inertia();
  if (nominal_inertia) *nominal_inertia = nominal.model().Inertia();
}

}  // namespace

SimulationResult Simulate(const SimulationConfig& config,
                          const std::function<void(double time)>& progress) {
  // Every sample is kept: a run whose samples would fill half the machine's memory is
  // refused before it starts, rather than ending in an allocation failure.
  const double samples =
      static_cast<double>(Simulator::Periods(config.scenario.duration, config.control.sample_time)) +
      1.0;
  const double bytes = samples * sizeof(TrajectorySample);
  const double memory = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) *
                        static_cast<double>(::sysconf(_SC_PAGE_SIZE));
  if (memory > 0.0 && bytes > 0.5 * memory) {
    std::ostringstream message;
    message << "scenario.duration = " << config.scenario.duration
            << " s at control.sample_time = " << config.control.sample_time << " s is "
            << samples << " samples, whose trajectory (" << bytes / 1e9
            << " GB) would take over half this machine's memory (" << memory / 1e9
            << " GB): shorten the run or lengthen the sample time";
    throw std::invalid_argument(message.str());
  }
  SimulationResult result;
  result.trajectory.reserve(static_cast<std::size_t>(samples));
  MetricsAccumulator metrics(config.metrics);
  RunClosedLoop(config,
                [&](const TrajectorySample& sample) {
                  result.trajectory.push_back(sample);
                  metrics.Add(sample);
                  if (progress && result.trajectory.size() % 10000 == 0) progress(sample.time);
                  return true;
                },
                &result.inertia, &result.nominal_inertia);
  result.metrics = metrics.Result();
  return result;
}

void SimulateStream(const SimulationConfig& config, const Simulator::SampleSink& sink) {
  RunClosedLoop(config, sink, nullptr, nullptr);
}

nlohmann::json MetricsToJson(const Metrics& m) {
  return {
      {"convergence_time", m.convergence_time ? nlohmann::json(*m.convergence_time) : nullptr},
      {"iae", m.iae},
      {"ise", m.ise},
      {"itae", m.itae},
      {"steady_rms_error", m.steady_rms_error ? nlohmann::json(*m.steady_rms_error) : nullptr},
      {"max_abs_current", m.max_abs_current},
      {"chattering", m.chattering},
      {"final_uncertainty_estimate", m.final_uncertainty_estimate},
  };
}

nlohmann::json SimulationResultToJson(const SimulationConfig& config,
                                      const SimulationResult& result) {
  nlohmann::json metrics = MetricsToJson(result.metrics);
  metrics["tolerance"] = config.metrics.tolerance;
  nlohmann::json units = {{"convergence_time", "s"}, {"tolerance", "rad"},
                          {"iae", "rad*s"},          {"ise", "rad^2*s"},
                          {"itae", "rad*s^2"},       {"steady_rms_error", "rad"},
                          {"max_abs_current", "A"},  {"chattering", "A/s"},
                          {"final_uncertainty_estimate", "rad/s^2"}};
  return {{"controller", config.controller},
          {"metrics", metrics},
          {"units", units},
          {"plant", {{"inertia", result.inertia}, {"nominal_inertia", result.nominal_inertia}}},
          {"samples", result.trajectory.size()},
          {"config", ConfigToJson(config)}};
}

}  // namespace frictune
