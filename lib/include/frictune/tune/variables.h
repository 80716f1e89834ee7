#pragma once

#include <string>
#include <vector>

#include "frictune/sim/config.h"

namespace frictune {

// One decision variable of a tune: a numeric configuration setting with its search
// bounds. Variables spanning decades are searched on log10 of their value so that every
// decade gets the same share of the search.
struct TunedVariable {
  std::string name;   // short name in results, e.g. "k", "gamma", "delta"
  std::string key;    // the configuration key it sets, e.g. "anftsm.gamma"
  double lower = 0.0; // bounds of the value, lower < upper (both > 0 when log)
  double upper = 1.0;
  bool log = false;

  // The value <-> the optimiser's coordinate (log10 of the value when log).
  double ToSearch(double value) const;
  double FromSearch(double u) const;
  // Throws std::invalid_argument naming the variable for bad bounds.
  void Validate() const;
};

// The variables of a controller kind (anftsm, smc, tsm, ntsm, pid), default ones first:
//   anftsm  k [0.1, 500] log, k1 [1, 5000] log, k2 [0.3, 100] log, gamma [10, 1e7] log,
//           delta (boundary layer) [1e-3, 0.5] log; optional a1 [1.2, 3], a2 [1.05, 1.95],
//           eta [0.01, 20] log
//   smc     lambda [0.5, 200] log, k [0.1, 500] log, switching_gain [0.1, 200] log,
//           delta [1e-3, 0.5] log
//   tsm     alpha [0.5, 200] log, switching_gain, delta (as smc)
//   ntsm    beta [0.5, 200] log, switching_gain, delta (as smc)
//   pid     kp [10, 1e5] log, ki [1, 1e6] log, kd [1, 2000] log
// Throws std::invalid_argument naming an unknown kind.
std::vector<TunedVariable> ControllerVariables(const std::string& controller);
// The default ones of ControllerVariables (all but a1, a2, eta for anftsm).
std::vector<TunedVariable> DefaultVariables(const std::string& controller);

// Variables from a comma-separated list; each item is a short name of the controller's
// (e.g. "gamma") or KEY:LOWER:UPPER[:log] for any numeric configuration setting
// (e.g. "plant.arm_inertia:0.05:0.5"). Throws std::invalid_argument naming a bad item.
std::vector<TunedVariable> ParseVariables(const std::string& list, const std::string& controller);

// The values of `variables` in `config` (clamped into their bounds) and the other way.
std::vector<double> ReadVariables(const std::vector<TunedVariable>& variables,
                                  const SimulationConfig& config);
void WriteVariables(const std::vector<TunedVariable>& variables, const std::vector<double>& values,
                    SimulationConfig* config);

}  // namespace frictune
