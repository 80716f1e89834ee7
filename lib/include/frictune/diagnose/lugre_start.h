#pragma once

#include <string>
#include <vector>

#include "frictune/friction/data_scale.h"
#include "frictune/friction/friction_model.h"
#include "frictune/identify/fit.h"
#include "frictune/identify/model_data.h"

namespace frictune {

// Per row of a time-ordered log: the travel [rad] since the speed last changed sign (or
// time stopped advancing: the next pass of a log), and the row where that happened.
// LuGre's bristle deflection relaxes to its steady value over a travel of g / sigma0
// (<= |torque| / sigma0), by e^-6 = 0.25 % after kBristlesSettle times that.
struct ReversalTravel {
  std::vector<double> travel;     // [rad]
  std::vector<std::size_t> since; // the row of the last reversal
};
ReversalTravel TravelSinceReversal(const ModelData& data);
constexpr double kBristlesSettle = 6.0;

// A start for the local fit of a model with LuGre, found by a short deterministic
// multi-start, since one local fit from the model without LuGre stays in that model's basin.
struct LugreStart {
  std::vector<double> params;  // the best start, already fitted by Ceres on `rows`
  std::string method;          // how it was found, in words
  std::size_t rows = 0;        // rows the search ran on
};

// `model` holds LuGre; `static_fit` is the fit of the same model without it (the current
// model, or the model without LuGre when it is the one diagnosed). Ceres runs from
//   1. the static fit with sigma1 = 0 and sigma0 at each of `stiffness_starts` points
//      spread evenly over sigma0's log box: this finds the stiffness, but often leaves the
//      Stribeck parameters in a basin of their own, since the static fit bent them to
//      the bristles' lag;
//   2. the static model fitted by the separable solver to the rows where the bristles have
//      settled, with that stiffness: the rows after a travel of more than
//      k |torque| / sigma0 since the speed's last change of sign (k = 6 and 12; the
//      deflection relaxes over a travel of g / sigma0 <= |torque| / sigma0, and on
//      deceleration towards the next reversal its lag grows again, so no single k suits
//      every log). There the torque is the static curve, whose global fit is exact.
// The start of lowest J_e wins. On more than 3,000 rows the Ceres runs use 10 contiguous
// blocks spread along the log (3,000 rows in all: LuGre's state needs contiguous rows, and
// across a gap it settles), and the settled rows are thinned to 3,000.
// Deterministic for given data. Throws std::invalid_argument for a model without LuGre.
LugreStart FindLugreStart(const ModelData& data, const FrictionModel& model, const DataScale& scale,
                          const ParameterBounds& bounds, const Fit& static_fit, int stiffness_starts = 4);

}  // namespace frictune
