#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "frictune/data/measurements.h"
#include "frictune/diagnose/model_score.h"
#include "frictune/diagnose/residual_structure.h"
#include "frictune/friction/friction_model.h"

namespace frictune {

// How a diagnosis decides (docs/diagnosis.md, "The decision rule").
struct DiagnoseOptions {
  int folds = 5;                 // cross-validation folds, >= 2
  double bic_margin = 10.0;      // BIC fall that counts as strong evidence, > 0
  double held_out_margin = 0.01; // relative fall of the held-out RMS demanded, in [0, 1)
  // |Spearman correlation| of a signal with time above which an effect of that signal
  // cannot be told from a drift in time, in (0, 1].
  double time_confound = 0.95;
  StructureOptions structure;
  // Threads for the candidates' fits, one candidate each at a time (0 = all cores), >= 0;
  // never changes the result.
  int threads = 0;

  // Throws std::invalid_argument naming a bad setting and its value.
  void Validate() const;
};

// One effect tried on top of the current model.
struct CandidateResult {
  Effect effect;
  std::string name;            // EffectSpecification(effect)
  ModelScore score;
  double delta_bic = 0.0;      // BIC of the current model minus the candidate's
  double delta_aicc = 0.0;
  double held_out_gain = 0.0;  // 1 - held-out RMS / current held-out RMS
  bool identified = false;     // its parameters are identified (rule 3)
  std::vector<std::string> targets;  // the structure keys it is meant to remove
  // Whether its targeted structure is gone; set when rules 1-3 hold (the residual test
  // is then run), otherwise not evaluated.
  std::optional<bool> targets_cleared;
  std::optional<ResidualStructure> structure;  // its residuals' structure, when tested
  // When its targeted structure remains in its own residuals but is gone with another
  // candidate fitted beside it (rule 4 beside a partner): that candidate's name.
  std::optional<std::string> cleared_with;
  bool qualifies = false;      // rules 1-4 hold
  std::string verdict;         // why it does or does not qualify, in words
};

// The outcome of one diagnosis of a model on some data.
struct Diagnosis {
  std::string source;
  std::size_t rows = 0;
  std::string folds_scheme;
  ModelScore current;                       // the model diagnosed
  ResidualStructure structure;              // where the current model fails
  std::vector<CandidateResult> candidates;  // best (lowest held-out RMS) first
  std::vector<std::string> skipped;         // effects not tried, "effect: reason"
  std::optional<std::string> missing_effect;
  // Effects (or "a drift in time", not in the library) that fit the data equally well;
  // then missing_effect is null.
  std::vector<std::string> indistinguishable;
  FrictionModel model_after;                // the current model, plus missing_effect
  std::vector<double> params_after;         // its fit, when missing_effect is named
  double rms_after = 0.0, held_out_rms_after = 0.0;
  ResidualStructure structure_after;        // residual structure of model_after
  // The RMS residual in each region where the current model's bias is largest (a
  // significant binned test), before and after adding missing_effect.
  struct RegionError {
    std::string where;
    int rows = 0;
    double rms_before = 0.0, rms_after = 0.0;  // [N*m]
  };
  std::vector<RegionError> failing_regions;
  bool remaining_structure = false;
  // Structure that no effect of the library explains (no candidate qualifies), in words.
  std::vector<std::string> unexplained;
  std::vector<std::string> notes;
};

// Fits `model` to `data`, tests its residuals against every signal, tries every
// applicable effect the model lacks on top of it, and names the missing one by the rule
// of docs/diagnosis.md:
//   1. its BIC is lower than the current model's by at least bic_margin;
//   2. its held-out RMS is lower than the current model's by at least held_out_margin;
//   3. its parameters are identified: none flagged by the fit's uncertainty (other than
//      for a branch without data), and at least one whose 95 % interval excludes its
//      no-effect value (0 for a coefficient, 2 for a Stribeck exponent);
//   4. the residual structure it targets (its signal) is no longer significant, in its
//      own residuals or in those of the model with one other candidate beside it, against
//      which it still lowers BIC by bic_margin (cleared_with names that candidate).
// The best qualifying candidate by held-out RMS is named unless another that meets 1-3 is
// within bic_margin of its BIC, or another predicts the held-out rows better by more
// than held_out_margin (then both are reported indistinguishable), or its signal moves
// monotonically with time (then it is indistinguishable from a drift in time).
// A `start` (may be null) is a fit of `model` already found, the step before's
// params_after: Ceres refines from it beside the separable solver, whose coarse grid over
// several non-linear parameters can stop in another basin, and the lower J_e is kept.
// Throws DataError for too little data to cross-validate or a bad column, and
// std::invalid_argument for bad options.
Diagnosis Diagnose(const Measurements& data, const FrictionModel& model, const DiagnoseOptions& options,
                   const std::vector<double>* start = nullptr);

// Diagnoses, adds the missing effect and diagnoses again from its fit, until nothing is
// missing or every effect is in the model. Each step's diagnosis is given to `step` (may be empty)
// as it completes and returned in order.
std::vector<Diagnosis> DiagnoseUntilComplete(const Measurements& data, const FrictionModel& model,
                                             const DiagnoseOptions& options,
                                             const std::function<void(const Diagnosis&)>& step = {});

// The data with an `acceleration` column differentiated from speed over time
// (data/differentiate.h) when they have `time` but no acceleration, so that the residuals
// can be tested against it and every fold of a cross-validation sees the same values.
Measurements WithAcceleration(const Measurements& data);

}  // namespace frictune
