#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "frictune/friction/friction_model.h"
#include "frictune/friction/parameter_layout.h"
#include "frictune/identify/uncertainty.h"

namespace frictune {

// What one method of a pipeline (e.g. the ceres of ga+ceres) did, as the method itself
// reports it: for Ceres its Solver::Summary, for NLopt its result code.
struct FitStage {
  std::string method;            // e.g. "ga", "ceres", "nlopt:LN_BOBYQA"
  std::string termination;       // short outcome, e.g. "CONVERGENCE", "XTOL_REACHED"
  std::string message;           // the method's own explanation, may be empty
  int iterations = 0;
  std::int64_t evaluations = 0;  // passes over the data (cost, or cost and derivatives)
  double seconds = 0.0;
  // The objective the method minimised and its value before and after; "J_e" unless a
  // robust loss replaced it (then 1/2 sum rho(e_I^2), e.g. "huber(0.1)").
  std::string objective = "J_e";
  double initial_cost = std::numeric_limits<double>::quiet_NaN();  // NaN: no start point
  double final_cost = std::numeric_limits<double>::quiet_NaN();
};

// The outcome of one identification: the model, its parameters, how well they fit, and
// what the method did to get them.
struct Fit {
  std::string method;               // e.g. "ga", "ga+ceres"
  FrictionModel model;              // the base model and its effects
  ParameterLayout layout;           // names, units, groups of `params`
  std::vector<double> params;       // in the layout's order
  // False for the parameters of a branch without data: their values mean nothing.
  std::vector<bool> identified;
  ParameterBounds bounds;           // the box the method searched
  double cost = 0.0;                // J_e, eq. (29) [N^2*m^2]
  double rms = 0.0;                 // RMS residual [N*m]
  std::size_t samples = 0;          // rows fitted
  std::int64_t evaluations = 0;     // cost evaluations spent
  int iterations = 0;               // generations or solver iterations
  double seconds = 0.0;             // wall time
  std::string termination;          // why the method stopped, in words
  std::vector<double> cost_history; // best J_e after each iteration, where recorded
  std::vector<std::string> notes;   // warnings about the fit, one sentence each
  std::vector<FitStage> stages;     // one per method of the pipeline, in order
  std::optional<FitUncertainty> uncertainty;  // where the method estimated it

  // A parameter's value by name; throws std::invalid_argument for an unknown name.
  double Param(const std::string& name) const;
};

}  // namespace frictune
