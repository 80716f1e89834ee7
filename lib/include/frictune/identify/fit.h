#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "frictune/friction/stribeck.h"
#include "frictune/identify/bounds.h"

namespace frictune {

// The outcome of one identification: the parameters, how well they fit, and what the
// method did to get them.
struct Fit {
  std::string method;               // e.g. "ga", "ga+ceres"
  StribeckParameters params;        // eq. (27) order
  // False for the parameters of a branch without data: their values mean nothing.
  std::array<bool, StribeckParameters::kSize> identified{};
  StribeckBounds bounds;            // the box the method searched
  double cost = 0.0;                // J_e, eq. (29) [N^2*m^2]
  double rms = 0.0;                 // RMS residual [N*m]
  std::size_t samples = 0;          // rows fitted
  std::int64_t evaluations = 0;     // cost evaluations spent
  int iterations = 0;               // generations or solver iterations
  double seconds = 0.0;             // wall time
  std::string termination;          // why the method stopped, in words
  std::vector<double> cost_history; // best J_e after each iteration, where recorded
  std::vector<std::string> notes;   // warnings about the fit, one sentence each
};

}  // namespace frictune
