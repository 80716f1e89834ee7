#pragma once

#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "frictune/control/controller.h"
#include "frictune/control/nominal_model.h"
#include "frictune/plant/manipulator.h"
#include "frictune/sim/config.h"
#include "frictune/sim/metrics.h"
#include "frictune/sim/simulator.h"
#include "frictune/sim/trajectory.h"

namespace frictune {

// The controllers a configuration can name, in the order of the command's help.
const std::vector<std::string>& ControllerKinds();

// The true plant of a configuration (its payload, its friction model). These, Simulate and
// SimulateStream use the configuration's resolved friction (ResolveFriction), or resolve
// it for the call when it is not.
Manipulator MakePlant(const SimulationConfig& config);
// What the controller knows: the nominal payload, and the compensation friction.
NominalModel MakeNominalModel(const SimulationConfig& config);
// The controller named by controller.kind, with its settings.
std::unique_ptr<Controller> MakeController(const SimulationConfig& config,
                                           const NominalModel& model);

struct SimulationResult {
  Trajectory trajectory;
  Metrics metrics;
  double inertia = 0.0;          // the true plant's J [kg*m^2]
  double nominal_inertia = 0.0;  // the controller's J [kg*m^2]
};

// Builds everything from the configuration, runs the closed loop and measures it, calling
// `progress` (when given) with the simulated time every 10,000 samples. Throws
// std::invalid_argument naming the first bad setting by its key.
SimulationResult Simulate(const SimulationConfig& config,
                          const std::function<void(double time)>& progress = nullptr);

// The closed loop of Simulate, each sample handed to `sink` and none kept: what a caller
// that needs only figures of merit runs (feed a MetricsAccumulator), on a configuration
// whose friction is resolved once (ResolveFriction) for many runs. Throws as Simulate does.
void SimulateStream(const SimulationConfig& config, const Simulator::SampleSink& sink);

// The metrics under the contract's keys (convergence_time null when the error never
// settles), in SI units.
nlohmann::json MetricsToJson(const Metrics& metrics);

// {"controller", "metrics": {...}, "plant": {...}, "config": {...}} with the metric keys
// of the contract (convergence_time null when the error never settles).
nlohmann::json SimulationResultToJson(const SimulationConfig& config,
                                      const SimulationResult& result);

}  // namespace frictune
