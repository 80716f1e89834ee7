#include "frictune/diagnose/cross_validation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>

#include "frictune/data/csv_reader.h"
#include "frictune/diagnose/lugre_start.h"
#include "frictune/identify/ceres_identifier.h"
#include "frictune/identify/objective.h"

namespace frictune {
namespace {

constexpr int kBlocksPerFold = 10;
constexpr int kMinRowsPerBlock = 20;
constexpr int kSpareSpeeds = 5;

// A refit from a nearby optimum converges in a few iterations; the tolerances are those
// of a score (a relative change of J_e of 1e-7 moves the held-out RMS by far less than
// the noise), not of a published parameter value.
CeresIdentifier::Options RefitOptions() {
  CeresIdentifier::Options options;
  options.max_iterations = 25;
  options.function_tolerance = 1e-7;
  options.gradient_tolerance = 1e-10;
  options.parameter_tolerance = 1e-8;
  return options;
}

// The training rows of fold `held_out`. With LuGre, across a held-out block the model's
// bristle state relaxes as if the first speed after it had been held, which is wrong when
// the speed reversed in or just before the block; the rows whose state is unknown for
// that reason (a block lies between the last reversal, or the row before it, and the
// row, and the travel since the reversal is below kBristlesSettle |torque| / sigma0 at
// `start`'s stiffness) leave the training set too.
ModelData TrainingRows(const ModelData& data, const CrossValidationFolds& folds, int held_out,
                       const FrictionModel& model, const std::vector<double>& start) {
  ModelData training = SubsetRows(data, folds, held_out, false);
  const int lugre = model.OffsetOf(EffectKind::kLugre);
  if (lugre < 0) return training;
  const ReversalTravel travel = TravelSinceReversal(data);
  std::vector<std::size_t> last_held(data.size());  // 1 + the last held-out row before each row, 0 for none
  for (std::size_t i = 1; i < data.size(); ++i) {
    last_held[i] = folds.fold[i - 1] == held_out ? i : last_held[i - 1];
  }
  training.samples.clear();
  training.torque.clear();
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (folds.fold[i] == held_out) continue;
    const bool gap_since_reversal = last_held[i] > 0 && last_held[i] >= travel.since[i];
    if (gap_since_reversal && travel.travel[i] < kBristlesSettle * std::abs(data.torque[i]) / start[lugre]) continue;
    training.samples.push_back(data.samples[i]);
    training.torque.push_back(data.torque[i]);
  }
  return training;
}

}  // namespace

CrossValidationFolds MakeFolds(const ModelData& data, int folds) {
  if (folds < 2) throw std::invalid_argument("folds must be >= 2, while " + std::to_string(folds) + " was given");
  CrossValidationFolds result;
  result.count = folds;
  result.fold.assign(data.size(), 0);
  for (int branch = 0; branch < 2; ++branch) {
    std::set<double> speeds;
    for (const FrictionSample& s : data.samples) {
      if ((s.speed > 0.0) == (branch == 0)) speeds.insert(std::abs(s.speed));
    }
    if (!speeds.empty() && speeds.size() < static_cast<std::size_t>(folds + kSpareSpeeds)) {
      throw DataError(data.source + ": too little data to cross-validate: the " +
                      (branch == 0 ? "positive" : "negative") + " branch has " +
                      std::to_string(speeds.size()) + " distinct speeds, and " + std::to_string(folds) +
                      "-fold cross-validation needs at least " + std::to_string(folds + kSpareSpeeds));
    }
  }
  if (data.has_time) {
    const std::size_t blocks = static_cast<std::size_t>(folds) * kBlocksPerFold;
    if (data.size() < blocks * kMinRowsPerBlock) {
      throw DataError(data.source + ": too little data to cross-validate: " + std::to_string(data.size()) +
                      " rows of a time-ordered log, and " + std::to_string(folds) + " folds of " +
                      std::to_string(kBlocksPerFold) + " blocks need at least " +
                      std::to_string(blocks * kMinRowsPerBlock));
    }
    std::vector<std::size_t> order(data.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return data.samples[a].time < data.samples[b].time;
    });
    for (std::size_t r = 0; r < order.size(); ++r) {
      result.fold[order[r]] = static_cast<int>((r * blocks / order.size()) % folds);
    }
    result.scheme = std::to_string(folds) + " folds of " + std::to_string(kBlocksPerFold) +
                    " interleaved contiguous blocks in time order";
    return result;
  }
  std::map<double, int> fold_of;  // signed speed -> fold
  for (int branch = 0; branch < 2; ++branch) {
    std::set<double> speeds;
    for (const FrictionSample& s : data.samples) {
      if ((s.speed > 0.0) == (branch == 0)) speeds.insert(std::abs(s.speed));
    }
    int rank = 0;
    for (double speed : speeds) fold_of[branch == 0 ? speed : -speed] = rank++ % folds;
  }
  for (std::size_t i = 0; i < data.size(); ++i) result.fold[i] = fold_of[data.samples[i].speed];
  result.scheme = std::to_string(folds) + " folds by distinct speed, dealt in turn along each branch";
  return result;
}

ModelData SubsetRows(const ModelData& data, const CrossValidationFolds& folds, int held_out, bool keep) {
  ModelData subset = data;
  subset.samples.clear();
  subset.torque.clear();
  for (std::size_t i = 0; i < data.size(); ++i) {
    if ((folds.fold[i] == held_out) == keep) {
      subset.samples.push_back(data.samples[i]);
      subset.torque.push_back(data.torque[i]);
    }
  }
  return subset;
}

double HeldOutRms(const ModelData& data, const FrictionModel& model, const ParameterBounds& bounds,
                  const std::vector<double>& start, const CrossValidationFolds& folds) {
  const CeresIdentifier refit(RefitOptions());
  double squares = 0.0;
  for (int f = 0; f < folds.count; ++f) {
    const ModelData training = TrainingRows(data, folds, f, model, start);
    IdentifyProblem problem;
    problem.data = &training;
    problem.model = model;
    problem.bounds = bounds;
    problem.start = &start;
    const Fit fit = refit.Identify(problem);
    const std::vector<double> residual = ModelResiduals(model, fit.params, data);
    for (std::size_t i = 0; i < data.size(); ++i) {
      if (folds.fold[i] == f) squares += residual[i] * residual[i];
    }
  }
  return std::sqrt(squares / static_cast<double>(data.size()));
}

}  // namespace frictune
