#pragma once

#include "frictune/identify/identifier.h"
#include "frictune/optimize/genetic_algorithm.h"

namespace frictune {

// The paper's identifier (section 3.3): the genetic algorithm minimising J_e of
// eq. (29) of any friction model over the search box, on the layout's search scales. It is
// a global method: a start point is not used.
class GeneticIdentifier : public Identifier {
 public:
  // The genes: each parameter on its layout's search scale by default (ln vs, since vs
  // spans decades), or every parameter's value itself, as in the paper.
  enum class SearchScales { kLayout, kLinear };
  explicit GeneticIdentifier(GeneticAlgorithm::Options options,
                             SearchScales scales = SearchScales::kLayout)
      : algorithm_(std::move(options)), scales_(scales) {}
  std::string Name() const override { return "ga"; }
  Fit Identify(const IdentifyProblem& problem) const override;

 private:
  GeneticAlgorithm algorithm_;
  SearchScales scales_;
};

}  // namespace frictune
