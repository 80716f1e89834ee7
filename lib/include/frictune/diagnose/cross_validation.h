#pragma once

#include <string>
#include <vector>

#include "frictune/friction/friction_model.h"
#include "frictune/identify/fit.h"
#include "frictune/identify/model_data.h"

namespace frictune {

// Which rows are held out together when a model is scored on data it was not fitted to.
//
// - A time-ordered log (a `time` column): the rows, in time order, are cut into
//   `folds` x 10 contiguous blocks and block b goes to fold b mod `folds`. Neighbouring
//   samples share their noise-free neighbourhood (and LuGre's state), so holding out
//   single rows would let a model that memorises the neighbourhood look good; holding out
//   whole blocks leaks only at the blocks' two ends, while every fold still spans the
//   whole log (each speed range, temperature and payload), so no fold asks the model to
//   extrapolate.
// - A sweep (no `time`): the distinct speeds of each branch, sorted, are dealt to the
//   folds in turn, and all rows at one speed (repeats, payloads) stay in one fold. A
//   held-out speed lies between fitted ones: the score asks the model to interpolate the
//   friction curve, which is what an effect that only fits the noise at one speed cannot.
struct CrossValidationFolds {
  int count = 0;
  std::vector<int> fold;  // per row, 0..count-1
  std::string scheme;     // in words, for the output
};

// Throws DataError ("too little data to cross-validate: ...") when a branch with rows has
// fewer than `folds` + 5 distinct speeds (a training set must keep more speeds than the
// base model's four parameters of the branch), or a log has fewer than 20 rows per
// block; std::invalid_argument for folds < 2.
CrossValidationFolds MakeFolds(const ModelData& data, int folds);

// The rows of `data` whose fold is not `held_out` (or is, with `keep` false), in order.
ModelData SubsetRows(const ModelData& data, const CrossValidationFolds& folds, int held_out, bool keep);

// The held-out RMS [N*m]: for each fold, `model` is refitted on the other folds by Ceres
// started from `start` (the model's fit to all rows, so that each refit only moves to the
// training set's nearby optimum) and its residuals on the fold's rows collected; the
// model runs over all rows in order so that a dynamic model's state is carried through the
// held-out blocks. With LuGre the training set also leaves out the rows after a held-out
// block whose bristle state the block hides (a reversal in or just before it, and less
// than kBristlesSettle |torque| / sigma0 of travel since, at `start`'s stiffness;
// lugre_start.h): across the gap the model would carry a state the data never had.
double HeldOutRms(const ModelData& data, const FrictionModel& model, const ParameterBounds& bounds,
                  const std::vector<double>& start, const CrossValidationFolds& folds);

}  // namespace frictune
