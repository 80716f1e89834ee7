#pragma once

#include <string>

#include "frictune/identify/fit.h"

namespace frictune {

// A terminal table of one fit: each parameter with its unit and search bounds (and, when
// the fit has an uncertainty, its standard error and 95 % interval, or why it is poorly
// identified), then J_e, the RMS residual (also as a share of the mean |torque|),
// evaluations, wall time, and what each stage of a pipeline reported.
// `mean_abs_torque` is of the fitted data [N*m].
std::string FormatFitTable(const Fit& fit, double mean_abs_torque);

}  // namespace frictune
