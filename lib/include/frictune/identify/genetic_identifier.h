#pragma once

#include "frictune/identify/identifier.h"
#include "frictune/optimize/genetic_algorithm.h"

namespace frictune {

// The paper's identifier (section 3.3): the genetic algorithm minimising J_e of
// eq. (29) of any friction model over the search box, on the layout's search scales. It is
// a global method: a start point is not used.
class GeneticIdentifier : public Identifier {
 public:
  explicit GeneticIdentifier(GeneticAlgorithm::Options options) : algorithm_(std::move(options)) {}
  std::string Name() const override { return "ga"; }
  Fit Identify(const IdentifyProblem& problem) const override;

 private:
  GeneticAlgorithm algorithm_;
};

}  // namespace frictune
