#pragma once

#include <string>
#include <vector>

#include "frictune/diagnose/cross_validation.h"
#include "frictune/friction/friction_model.h"
#include "frictune/identify/fit.h"
#include "frictune/identify/model_data.h"

namespace frictune {

// A model fitted to all rows and scored three ways: in-sample RMS, held-out RMS by
// cross-validation, and information criteria. With N rows, k fitted parameters and
// SSE = 2 J_e (eq. 29):
//   AICc = N ln(SSE / N) + 2 k + 2 k (k + 1) / (N - k - 1)   (Hurvich and Tsai, 1989)
//   BIC  = N ln(SSE / N) + k ln N                             (Schwarz, 1978)
// A difference in BIC of 10 or more is "very strong" evidence for the lower (Kass and
// Raftery, JASA 90, 1995), the margin the diagnosis demands.
struct ModelScore {
  Fit fit;                    // with its uncertainty
  std::string method;         // how it was fitted, e.g. "separable", "ceres from the base fit"
  double rms = 0.0;           // [N*m], in-sample
  double held_out_rms = 0.0;  // [N*m]
  double aicc = 0.0, bic = 0.0;
  int parameters = 0;         // k: parameters of branches with data
  std::vector<double> residuals;  // per row, in-sample
};

// Fits `model` to `data` and scores it in sample: RMS, residuals and information
// criteria, without the held-out RMS (left 0). Where the separable solver applies
// (SeparableInapplicability empty) it gives the fit on up to 3,000 rows; with a `start`
// (the current model's fit extended by the new effect's neutral values, SeededStart)
// Ceres also runs from there and the fit of lower J_e is kept. On more rows the
// separable solver fits every k-th row (3,000 in all) and Ceres refines on every row from
// that or `start`, whichever has the lower J_e. Without the separable solver (LuGre)
// Ceres starts from `start`, or from its own data-derived guess.
ModelScore ScoreInSample(const ModelData& data, const FrictionModel& model, const ParameterBounds& bounds,
                         const std::vector<double>* start);

// ScoreInSample and the held-out RMS over `folds`.
ModelScore ScoreModel(const ModelData& data, const FrictionModel& model, const ParameterBounds& bounds,
                      const std::vector<double>* start, const CrossValidationFolds& folds);

// A start point for `model` from fits of models with fewer effects: the parameters it
// shares by name with `from` keep that fit's values, then those it shares with `also`
// (may be null); the others start at their spec's initial value (or the middle of the
// box), inside `bounds`.
std::vector<double> SeededStart(const FrictionModel& model, const DataScale& scale,
                                const ParameterBounds& bounds, const Fit& from, const Fit* also = nullptr);

}  // namespace frictune
