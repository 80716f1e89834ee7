#pragma once

#include <vector>

#include "frictune/friction/friction_model.h"
#include "frictune/friction/parameter_layout.h"
#include "frictune/identify/model_data.h"

namespace frictune {

// A start point for the local methods (Ceres, NLopt) read off the data. The base
// parameters per branch, with speed and torque as magnitudes in the branch's direction:
//   sigma, Fc  the line through the rows at or above half the branch's top speed, where
//              the Stribeck term of eq. (25) has died out: |T| ~ Fc + sigma |v|;
//   Fs         the torque at the lowest speed less its viscous part;
//   vs         the speed where |T| - (Fc + sigma |v|) first falls below 1/e of its value
//              at the lowest speed (exp(-(v/vs)^2) = 1/e at v = vs), or the geometric
//              mean of the branch's speeds when it never does.
// Medians instead of means keep a few gross outliers from steering it. Effects start at
// their layout's initial value (no effect). Every value is clamped into `bounds`; a
// branch without data gets the middle of its box.
std::vector<double> DataDerivedGuess(const FrictionModel& model, const ModelData& data,
                                     const ParameterBounds& bounds);

// `start` moved into the box, where a local solver must begin.
std::vector<double> ClampToBounds(const std::vector<double>& start, const ParameterBounds& bounds);

}  // namespace frictune
