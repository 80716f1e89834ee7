#pragma once

#include "frictune/data/measurements.h"
#include "frictune/friction/stribeck.h"
#include "frictune/identify/bounds.h"

namespace frictune {

// A start point for the local methods (Ceres, NLopt) read off the data, per branch, with
// speed and torque as magnitudes in the branch's direction:
//   sigma, Fc  the line through the rows at or above half the branch's top speed, where
//              the Stribeck term of eq. (25) has died out: |T| ~ Fc + sigma |v|;
//   Fs         the torque at the lowest speed less its viscous part;
//   vs         the speed where |T| - (Fc + sigma |v|) first falls below 1/e of its value
//              at the lowest speed (exp(-(v/vs)^2) = 1/e at v = vs), or the geometric
//              mean of the branch's speeds when it never does.
// Medians instead of means keep a few gross outliers from steering it. Every value is
// clamped into `bounds`; a branch without data gets the middle of its box.
StribeckParameters DataDerivedGuess(const Measurements& data, const StribeckBounds& bounds);

// `start` moved into the box, where a local solver must begin.
StribeckParameters ClampToBounds(const StribeckParameters& start, const StribeckBounds& bounds);

}  // namespace frictune
