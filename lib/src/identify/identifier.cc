#include "frictune/identify/identifier.h"

#include <set>
#include <stdexcept>

#include "frictune/data/csv_reader.h"
#include "frictune/identify/objective.h"

namespace frictune {
namespace {

constexpr std::size_t kParametersPerBranch = StribeckParameters::kPerBranch;

// Distinct speeds of one sign; repeated runs at one speed add no information on shape.
std::size_t DistinctSpeeds(const Measurements& data, double sign) {
  std::set<double> speeds;
  for (double v : data.speed) {
    if (v * sign > 0.0) speeds.insert(v);
  }
  return speeds.size();
}

void CheckBranch(const Measurements& data, double sign, const char* branch, const char* names,
                 std::vector<std::string>* warnings) {
  const std::size_t speeds = DistinctSpeeds(data, sign);
  if (speeds == 0) {
    if (warnings) {
      warnings->push_back(data.source + ": no rows with " + branch + " speed, so " + names +
                          " are unidentifiable and not reported");
    }
    return;
  }
  if (speeds < kParametersPerBranch) {
    throw DataError(data.source + ": only " + std::to_string(speeds) + " distinct " + branch +
                    " speed(s), too few for the 4 parameters " + names + " (at least " +
                    std::to_string(kParametersPerBranch) + " are needed)");
  }
}

}  // namespace

BranchCoverage CheckIdentifiable(const Measurements& data, std::vector<std::string>* warnings) {
  BranchCoverage coverage;
  coverage.positive = data.CountPositive() > 0;
  coverage.negative = data.CountNegative() > 0;
  CheckBranch(data, 1.0, "positive", "Fc_pos, Fs_pos, vs_pos, sigma_pos", warnings);
  CheckBranch(data, -1.0, "negative", "Fc_neg, Fs_neg, vs_neg, sigma_neg", warnings);
  return coverage;
}

std::vector<bool> FittedParameters(const ParameterLayout& layout, const ModelData& data) {
  bool has[2] = {false, false};
  for (const FrictionSample& sample : data.samples) has[sample.speed > 0.0 ? 0 : 1] = true;
  std::vector<bool> fitted(layout.size());
  for (int i = 0; i < layout.size(); ++i) {
    const ParameterGroup group = layout[i].group;
    fitted[i] = group == ParameterGroup::kShared ? (has[0] || has[1])
                : group == ParameterGroup::kPositive ? has[0]
                                                     : has[1];
  }
  return fitted;
}

Fit ScoredFit(const IdentifyProblem& problem, const std::string& method,
              std::vector<double> params) {
  Fit fit;
  fit.method = method;
  fit.model = problem.model;
  fit.layout = problem.model.Layout(DataScale{});
  fit.params = std::move(params);
  fit.bounds = problem.bounds;
  const ModelObjective objective(problem.model, *problem.data);
  fit.cost = objective.Cost(fit.params.data());
  fit.rms = objective.Rms(fit.params.data());
  fit.samples = problem.data->size();
  fit.identified = FittedParameters(fit.layout, *problem.data);
  return fit;
}

void RecordStage(const FitStage& stage, Fit* fit) {
  fit->evaluations = stage.evaluations;
  fit->iterations = stage.iterations;
  fit->seconds = stage.seconds;
  fit->termination = stage.termination + (stage.message.empty() ? "" : ": " + stage.message);
  fit->stages.push_back(stage);
}

double Fit::Param(const std::string& name) const { return params.at(layout.IndexOf(name)); }

}  // namespace frictune
