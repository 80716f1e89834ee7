#include "frictune/diagnose/cross_validation.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "frictune/data/csv_reader.h"
#include "frictune/friction/synthetic.h"
#include "frictune/identify/objective.h"

namespace frictune {
namespace {

ModelData SweepData(int speeds_per_branch, int repeats) {
  SyntheticMotion motion;
  for (int k = 0; k < speeds_per_branch; ++k) {
    const double v = 0.02 * std::pow(250.0, k / double(speeds_per_branch - 1));
    motion.speeds.push_back(v);
    motion.speeds.push_back(-v);
  }
  motion.samples_per_speed = repeats;
  return PrepareModelData(GenerateMeasurements(PaperTable2Model(), motion, 0.02, 1), FrictionModel());
}

TEST(MakeFolds, ASweepKeepsEachSpeedInOneFoldAndDealsSpeedsInTurn) {
  const ModelData data = SweepData(20, 3);
  const CrossValidationFolds folds = MakeFolds(data, 5);
  std::map<double, std::set<int>> folds_of_speed;
  for (std::size_t i = 0; i < data.size(); ++i) folds_of_speed[data.samples[i].speed].insert(folds.fold[i]);
  for (const auto& [speed, set] : folds_of_speed) EXPECT_EQ(set.size(), 1u) << speed;
  // Along each branch consecutive speeds go to consecutive folds: 4 speeds per fold.
  std::map<int, int> speeds_in_fold;
  for (const auto& [speed, set] : folds_of_speed) speeds_in_fold[*set.begin()] += speed > 0.0;
  for (int f = 0; f < 5; ++f) EXPECT_EQ(speeds_in_fold[f], 4);
}

TEST(MakeFolds, ALogIsCutIntoInterleavedContiguousBlocks) {
  SyntheticMotion motion;
  motion.kind = SyntheticMotion::Kind::kSinusoid;
  motion.duration = 10.0;
  motion.sample_time = 0.01;
  motion.columns = {"time"};
  const ModelData data = PrepareModelData(GenerateMeasurements(PaperTable2Model(), motion, 0.02, 1), FrictionModel());
  const CrossValidationFolds folds = MakeFolds(data, 5);
  int changes = 0;
  for (std::size_t i = 1; i < data.size(); ++i) changes += folds.fold[i] != folds.fold[i - 1];
  EXPECT_EQ(changes, 49);  // 50 blocks
  EXPECT_EQ(folds.fold.front(), 0);
  EXPECT_EQ(folds.fold.back(), 4);
}

TEST(MakeFolds, TooFewSpeedsToCrossValidateSaySo) {
  const ModelData data = SweepData(8, 1);
  try {
    MakeFolds(data, 5);
    FAIL() << "no error";
  } catch (const DataError& error) {
    EXPECT_NE(std::string(error.what()).find("too little data to cross-validate"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("8 distinct speeds"), std::string::npos);
  }
}

TEST(HeldOutRms, IsNearTheNoiseForTheTrueModelAndAboveTheInSampleRms) {
  const ModelData data = SweepData(30, 4);
  const FrictionModel model;
  const CrossValidationFolds folds = MakeFolds(data, 5);
  const ParameterizedModel truth = PaperTable2Model();
  ParameterBounds bounds = model.Layout(DataScale{12.0, 0.02, 5.0}).DefaultBounds();
  const double held_out = HeldOutRms(data, model, bounds, truth.params, folds);
  const double in_sample = ModelObjective(model, data).Rms(truth.params.data());
  EXPECT_NEAR(held_out, 0.02, 0.003);
  // Refits to 80 % of the rows cannot beat the noise on the other 20 %.
  EXPECT_GT(held_out, 0.9 * in_sample);
}

}  // namespace
}  // namespace frictune
