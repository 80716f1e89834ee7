#pragma once

#include "frictune/identify/identifier.h"
#include "frictune/optimize/genetic_algorithm.h"

namespace frictune {

// The paper's identifier (section 3.3): the genetic algorithm minimising J_e of
// eq. (29) over the search box. It is a global method: a start point is not used.
class GeneticIdentifier : public Identifier {
 public:
  // The genes of the Stribeck speeds: ln vs by default, since vs spans decades, or vs
  // itself as in the paper.
  enum class StribeckSpeedGenes { kLogarithmic, kLinear };
  explicit GeneticIdentifier(GeneticAlgorithm::Options options,
                             StribeckSpeedGenes speeds = StribeckSpeedGenes::kLogarithmic)
      : algorithm_(std::move(options)), speeds_(speeds) {}
  std::string Name() const override { return "ga"; }
  Fit Identify(const IdentifyProblem& problem) const override;

 private:
  GeneticAlgorithm algorithm_;
  StribeckSpeedGenes speeds_;
};

}  // namespace frictune
