#pragma once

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

// The friction of a joint from a model name: "paper-table2" (Table 2), "none", or the
// path of an identify JSON (its params). Throws std::invalid_argument naming the file.
JointFriction FrictionFromModel(const std::string& model, double zero_speed_band);

// The two frictions of a closed loop, resolved from a configuration's names (files read,
// models built) so that many runs can share them: the plant's, and the one the controller
// compensates with (disabled when compensation is off). They are separate models, so a
// plant may carry friction the compensation does not know.
struct ResolvedFriction {
  JointFriction plant;
  JointFriction compensation;
};
// friction.model and friction.compensation of `config` resolved. Throws
// std::invalid_argument naming a file that cannot be read.
ResolvedFriction ResolveFriction(const SimulationConfig& config);

// The true plant of a configuration (its payload, its friction model).
Manipulator MakePlant(const SimulationConfig& config);
Manipulator MakePlant(const SimulationConfig& config, const JointFriction& friction);
// What the controller knows: the nominal payload, and the compensation friction.
NominalModel MakeNominalModel(const SimulationConfig& config);
NominalModel MakeNominalModel(const SimulationConfig& config, const JointFriction& compensation);
// The controller named by controller.kind, with its settings.
std::unique_ptr<Controller> MakeController(const SimulationConfig& config,
                                           const NominalModel& model);

struct SimulationResult {
  Trajectory trajectory;
  Metrics metrics;
  double inertia = 0.0;          // the true plant's J [kg*m^2]
  double nominal_inertia = 0.0;  // the controller's J [kg*m^2]
};

// Builds everything from the configuration, runs the closed loop and measures it.
// Throws std::invalid_argument naming the first bad setting by its key.
SimulationResult Simulate(const SimulationConfig& config);

// The closed loop of Simulate with frictions already resolved (friction.* of `config` are
// not read), each sample handed to `sink` and none kept: what a caller that needs only
// figures of merit runs (feed a MetricsAccumulator). Throws as Simulate does.
void SimulateStream(const SimulationConfig& config, const ResolvedFriction& friction,
                    const Simulator::SampleSink& sink);

// The metrics under the contract's keys (convergence_time null when the error never
// settles), in SI units.
nlohmann::json MetricsToJson(const Metrics& metrics);

// {"controller", "metrics": {...}, "plant": {...}, "config": {...}} with the metric keys
// of the contract (convergence_time null when the error never settles).
nlohmann::json SimulationResultToJson(const SimulationConfig& config,
                                      const SimulationResult& result);

}  // namespace frictune
