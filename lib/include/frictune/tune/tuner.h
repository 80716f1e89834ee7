#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "frictune/tune/objective.h"

namespace frictune {

// How to search.
struct TunerOptions {
  // "ga": the project's genetic algorithm (the identifier's), parallel over the population;
  // "nlopt:ALG" or "nlopt:ALG:LOCAL": an NLopt algorithm by name from the start gains
  // (LOCAL is the local algorithm of G_MLSL*/AUGLAG*, LN_BOBYQA when not given), the
  // scenarios run in parallel; "ga+nlopt:ALG[:LOCAL]": the GA, then NLopt polishing its
  // best with the last polish_share of the budget.
  std::string optimizer = "ga";
  // Objective evaluations of the search (each runs every scenario), a hard cap, >= 10; with
  // the GA its share must hold one generation, population evaluations (Validate names the
  // smallest budget that does). Evaluating the start and the result comes on top.
  std::int64_t budget = 1200;
  std::uint64_t seed = 1;
  int threads = 0;                // 0: all cores
  int population = 24;            // GA population, >= 4 (two islands)
  int stall_generations = 15;     // GA stops after this many generations without gain, 0: off
  double polish_share = 0.3;      // share of the budget for the polish of ga+nlopt, in (0, 1)
  // Called from the calling thread now and then: stage ("ga", "nlopt"), evaluations so
  // far in the stage and the best objective.
  std::function<void(const std::string& stage, std::int64_t evaluations, double best)> progress;

  // Throws std::invalid_argument naming the bad setting and its value.
  void Validate() const;
};

struct TuneResult {
  std::vector<double> start, tuned;  // variable values, in the objective's variable order
  Evaluation before, after;          // the objective at start and tuned
  std::int64_t evaluations = 0;      // objective evaluations made by the search
  // The best objective the search has found after each GA generation, then (ga+nlopt,
  // nlopt) after each NLopt evaluation; the start's objective is `before`, not in it.
  std::vector<double> objective_history;
  double seconds = 0.0;
  std::string termination;           // per stage, in words
  std::vector<std::string> unmet;    // requirements the tuned gains do not meet, by name
};

// Minimises a TuningObjective from the start values. The GA searches the variables' box
// in search coordinates (log10 for log variables); its selection is on fitness 1 / cost
// and so needs a positive cost, which the objective need not be: the GA is handed
// exp(J / J0) instead (J0 the start's objective, or 1 when it is not in (0, failure_cost)),
// a positive, order-preserving transform under which fitness depends only on differences
// of J (Boltzmann selection at temperature J0). NLopt minimises J itself. When no
// candidate beats the start, the start is returned (termination says so). The same seed
// gives the same gains for any thread count.
class Tuner {
 public:
  explicit Tuner(TunerOptions options);
  // Throws std::invalid_argument for a start of the wrong size.
  TuneResult Tune(const TuningObjective& objective, const std::vector<double>& start) const;
  const TunerOptions& options() const { return options_; }

 private:
  TunerOptions options_;
};

}  // namespace frictune
