#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "frictune/sim/metrics.h"
#include "frictune/tune/scenario.h"
#include "frictune/tune/variables.h"

namespace frictune {

// Weights of the per-scenario cost, each >= 0:
//   cost = convergence_time * T_c + itae * ITAE + chattering * C + saturation * S
//          + convergence_target * |T_c - target| + requirement penalties,
// T_c the convergence time [s] (the run's duration when it never settles), ITAE
// [rad*s^2], C the chattering [A/s], S the fraction of samples with the current at the
// drive's limit [-], target the scenario's target_convergence_time (the term is absent
// when it has none). Every term is >= 0, so a cost is never negative.
struct ObjectiveWeights {
  double convergence_time = 1.0;    // [1/s]
  double itae = 10.0;               // [1/(rad*s^2)]
  double chattering = 0.01;         // [s/A]
  double saturation = 2.0;          // [-]
  double convergence_target = 1.0;  // [1/s]
};

// Requirements a tuned controller must meet on every scenario; unset ones are not
// required. A requirement not met adds penalty * (1 + relative excess) to the scenario's
// cost: a step of at least `penalty` wherever it starts to fail, so that a candidate
// meeting it beats one that does not unless their other costs differ by more than that.
struct Requirements {
  std::optional<double> convergence_time;  // T_c <= this [s]
  std::optional<double> max_abs_current;   // |I| <= this at every sample [A]
  std::optional<double> chattering;        // C <= this [A/s]
  double penalty = 10.0;                   // > 0
};

struct ObjectiveSettings {
  ObjectiveWeights weights;
  Requirements requirements;
  // "worst": the largest weight * cost over the scenarios (robust, the default);
  // "mean": the weighted mean.
  std::string combine = "worst";
  // A run is stopped and called diverged once |e| exceeds this [rad] or turns NaN.
  double divergence_error = 1.0;
  // The cost of a diverged run or of a candidate the controller rejects; finite, far above
  // any run that completes.
  double failure_cost = 1e3;

  // Throws std::invalid_argument naming the first bad value.
  void Validate() const;
};

// Reads {"combine", "weights": {...}, "requirements": {...}, "divergence_error",
// "failure_cost"} into `settings` (keys not given keep their values). Throws
// std::invalid_argument naming `source` and the bad key.
void ApplyObjectiveJson(const nlohmann::json& json, const std::string& source,
                        ObjectiveSettings* settings);

// What one scenario gave.
struct ScenarioOutcome {
  Metrics metrics;
  double saturation = 0.0;   // fraction of samples at the current limit
  double cost = 0.0;
  bool failed = false;       // diverged, NaN or rejected
  std::string failure;       // why, when failed
  std::vector<std::string> violated;  // names of the requirements not met
};

struct Evaluation {
  double objective = 0.0;
  std::vector<ScenarioOutcome> scenarios;
};

// The tuning objective: the closed-loop simulation of every scenario with the candidate
// gains, each measured sample by sample (no trajectory kept), combined into one number to
// minimise. Never throws for a bad candidate: a run that diverges or gives NaN, or gains
// the controller's constructor rejects, cost `failure_cost`.
class TuningObjective {
 public:
  // Throws std::invalid_argument for no scenarios, bad variables or settings.
  TuningObjective(std::vector<TuneScenario> scenarios, std::vector<TunedVariable> variables,
                  ObjectiveSettings settings);

  // `values` in the variables' units (not the search coordinates). The scenarios run on
  // up to `threads` threads (1: the calling thread only); the result does not depend on it.
  Evaluation Evaluate(const std::vector<double>& values, int threads = 1) const;

  // The requirement not met anywhere: "name <= limit unit" texts with the worst value and
  // its scenario, e.g. "convergence_time <= 0.01 s (worst 1.2 s, '1.5 kg, paper start')".
  std::vector<std::string> UnmetRequirements(const Evaluation& evaluation) const;

  const std::vector<TuneScenario>& scenarios() const { return scenarios_; }
  const std::vector<TunedVariable>& variables() const { return variables_; }
  const ObjectiveSettings& settings() const { return settings_; }

 private:
  ScenarioOutcome Run(const TuneScenario& scenario, const std::vector<double>& values) const;

  std::vector<TuneScenario> scenarios_;
  std::vector<TunedVariable> variables_;
  ObjectiveSettings settings_;
};

}  // namespace frictune
