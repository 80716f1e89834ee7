#include "frictune/optimize/nlopt_minimizer.h"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "frictune/data/nearest_names.h"

namespace frictune {
namespace {

nlopt_algorithm AlgorithmFromName(const std::string& name) {
  const nlopt_algorithm algorithm = nlopt_algorithm_from_string(name.c_str());
  if (static_cast<int>(algorithm) < 0 || algorithm >= NLOPT_NUM_ALGORITHMS) {
    std::vector<std::string> names;
    for (int i = 0; i < NLOPT_NUM_ALGORITHMS; ++i) {
      names.push_back(nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(i)));
    }
    const std::string suggestion = DidYouMean(name, names);
    throw std::invalid_argument("unknown NLopt algorithm '" + name + "' (" +
                                (suggestion.empty() ? "" : suggestion + " ") +
                                "NLopt's names, e.g. LN_BOBYQA, LN_NELDERMEAD, LN_SBPLX, "
                                "LD_LBFGS, LD_SLSQP, GN_DIRECT_L, GN_CRS2_LM, GN_ISRES, "
                                "G_MLSL_LDS)");
  }
  return algorithm;
}

bool IsLocal(const std::string& name) {
  return name.rfind("LN_", 0) == 0 || name.rfind("LD_", 0) == 0;
}

bool NeedsGradient(const std::string& name) {
  return name.rfind("LD_", 0) == 0 || name.rfind("GD_", 0) == 0;
}

struct OptDeleter {
  void operator()(nlopt_opt opt) const { nlopt_destroy(opt); }
};
using Opt = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, OptDeleter>;

// The problem's variables as NLopt moves them, z of ToSearchCoordinates: z = ln x for a
// variable on the log scale (BoxProblem::log_scale), z = x otherwise.
struct Coordinates {
  std::vector<int> log;  // the variables on the log scale

  explicit Coordinates(const BoxProblem& problem) {
    for (int j = 0; j < static_cast<int>(problem.log_scale.size()); ++j) {
      if (problem.log_scale[j]) log.push_back(j);
    }
  }
  // x of z, into `x`.
  void FromSearch(const double* z, std::vector<double>* x) const {
    std::copy(z, z + x->size(), x->begin());
    for (int j : log) (*x)[j] = std::exp(z[j]);
  }
  // The gradient in x into the gradient in z, by the chain rule through x = exp(z).
  void ChainRule(const std::vector<double>& x, double* slope) const {
    for (int j : log) slope[j] *= x[j];
  }
};

// The cost as NLopt sees it, of z. Anything thrown inside is caught here, recorded and
// turned into a forced stop, because an exception must not unwind through NLopt's C
// frames.
struct Callback {
  const BoxProblem* problem = nullptr;
  const NloptMinimizer::CostAndGradient* gradient = nullptr;
  const NloptMinimizer::Options* options = nullptr;
  const Coordinates* coordinates = nullptr;
  nlopt_opt opt = nullptr;  // the optimiser running, to stop it
  std::int64_t evaluations = 0;
  double best = HUGE_VAL;
  std::vector<double> x;       // the point of the z being evaluated
  std::vector<double> best_x;  // NLopt may hand back another point when it fails
  std::vector<double> history;
  std::exception_ptr error;

  double Evaluate(const double* z, double* slope) {
    coordinates->FromSearch(z, &x);
    const double cost = slope ? (*gradient)(x.data(), slope) : problem->cost(x.data());
    if (slope) coordinates->ChainRule(x, slope);
    const double seen = std::isfinite(cost) ? cost : HUGE_VAL;
    ++evaluations;
    if (seen < best || best_x.empty()) {
      best = seen;
      best_x = x;
    }
    history.push_back(best);
    if (options->progress && evaluations % options->progress_interval == 0) {
      options->progress(evaluations, best);
    }
    return seen;
  }

  static double Function(unsigned, const double* x, double* slope, void* data) {
    auto* self = static_cast<Callback*>(data);
    try {
      return self->Evaluate(x, slope);
    } catch (...) {
      self->error = std::current_exception();
      nlopt_force_stop(self->opt);
      return HUGE_VAL;
    }
  }
};

void Check(nlopt_result result, nlopt_opt opt, const char* what) {
  if (result < 0) {
    const char* reason = nlopt_get_errmsg(opt);
    throw std::invalid_argument(std::string("NLopt rejected ") + what + ": " +
                                (reason ? reason : nlopt_result_to_string(result)));
  }
}

// `budget` evaluations at most, >= 1 (NLopt reads 0 as no limit).
void SetStopping(nlopt_opt opt, const std::string& name, const NloptMinimizer::Options& options,
                 std::int64_t budget) {
  Check(nlopt_set_maxeval(opt, static_cast<int>(budget)), opt, "the evaluation budget");
  if (options.max_seconds > 0.0) {
    Check(nlopt_set_maxtime(opt, options.max_seconds), opt, "the time budget");
  }
  if (!IsLocal(name)) return;
  Check(nlopt_set_xtol_rel(opt, options.relative_x_tolerance), opt, "xtol_rel");
  Check(nlopt_set_ftol_rel(opt, options.relative_f_tolerance), opt, "ftol_rel");
}

}  // namespace

bool NloptMinimizer::IsAlgorithm(const std::string& name) {
  const nlopt_algorithm algorithm = nlopt_algorithm_from_string(name.c_str());
  return static_cast<int>(algorithm) >= 0 && algorithm < NLOPT_NUM_ALGORITHMS;
}

bool NloptMinimizer::IsGlobal(const std::string& name) {
  return IsAlgorithm(name) && name.rfind("G", 0) == 0;
}

bool NloptMinimizer::NeedsLocalAlgorithm(const std::string& name) {
  return name.rfind("G_MLSL", 0) == 0 || name.rfind("AUGLAG", 0) == 0 ||
         name.rfind("GD_MLSL", 0) == 0 || name.rfind("GN_MLSL", 0) == 0;
}

NloptMinimizer::NloptMinimizer(Options options) : options_(std::move(options)) {
  AlgorithmFromName(options_.algorithm);
  if (NeedsLocalAlgorithm(options_.algorithm)) AlgorithmFromName(options_.local_algorithm);
  if (options_.max_evaluations < 1 || options_.max_evaluations > 2000000000) {
    throw std::invalid_argument("nlopt max_evaluations must be in [1, 2e9], while a value of " +
                                std::to_string(options_.max_evaluations) + " was detected");
  }
  if (!(options_.relative_x_tolerance >= 0.0) || !(options_.relative_f_tolerance >= 0.0) ||
      !(options_.max_seconds >= 0.0)) {
    throw std::invalid_argument("nlopt tolerances and max_seconds must be >= 0");
  }
  if (options_.progress_interval < 1) {
    throw std::invalid_argument("nlopt progress_interval must be >= 1, while a value of " +
                                std::to_string(options_.progress_interval) + " was detected");
  }
}

NloptMinimizer::Result NloptMinimizer::Minimize(const BoxProblem& problem,
                                                std::vector<double> start,
                                                const CostAndGradient& gradient) const {
  problem.Validate();
  const unsigned n = static_cast<unsigned>(problem.Dimension());
  if (start.size() != n) {
    throw std::invalid_argument("the start point has " + std::to_string(start.size()) +
                                " values for a problem of " + std::to_string(n) + " variables");
  }
  const bool uses_gradient = NeedsGradient(options_.algorithm) ||
                             (NeedsLocalAlgorithm(options_.algorithm) &&
                              NeedsGradient(options_.local_algorithm));
  if (uses_gradient && !gradient) {
    throw std::invalid_argument("NLopt algorithm " + options_.algorithm +
                                " needs the cost's gradient, which this problem does not give");
  }
  for (unsigned k = 0; k < n; ++k) {
    start[k] = std::min(std::max(start[k], problem.lower[k]), problem.upper[k]);
  }
  const auto started = std::chrono::steady_clock::now();
  const Coordinates coordinates(problem);
  const std::vector<double> lower = ToSearchCoordinates(problem.lower, problem.log_scale);
  const std::vector<double> upper = ToSearchCoordinates(problem.upper, problem.log_scale);
  std::vector<double> z = ToSearchCoordinates(std::move(start), problem.log_scale);

  Callback callback;
  callback.problem = &problem;
  callback.gradient = &gradient;
  callback.options = &options_;
  callback.coordinates = &coordinates;
  callback.x.resize(n);
  Opt opt(nlopt_create(AlgorithmFromName(options_.algorithm), n));
  Opt local;
  callback.opt = opt.get();
  nlopt_srand(options_.seed);
  Check(nlopt_set_lower_bounds(opt.get(), lower.data()), opt.get(), "the lower bounds");
  Check(nlopt_set_upper_bounds(opt.get(), upper.data()), opt.get(), "the upper bounds");
  Check(nlopt_set_min_objective(opt.get(), &Callback::Function, &callback), opt.get(),
        "the objective");
  // A global algorithm samples the box without looking at the start, which is counted
  // as a point seen, within the budget, so that the result is never worse than it.
  const bool evaluates_start = IsGlobal(options_.algorithm);
  const std::int64_t budget = options_.max_evaluations - (evaluates_start ? 1 : 0);
  if (budget > 0) SetStopping(opt.get(), options_.algorithm, options_, budget);
  if (NeedsLocalAlgorithm(options_.algorithm)) {
    local.reset(nlopt_create(AlgorithmFromName(options_.local_algorithm), n));
    SetStopping(local.get(), options_.local_algorithm, options_, options_.max_evaluations);
    Check(nlopt_set_local_optimizer(opt.get(), local.get()), opt.get(), "the local optimizer");
  }

  if (evaluates_start) callback.Evaluate(z.data(), nullptr);
  double cost = callback.best;
  const nlopt_result status =
      budget > 0 ? nlopt_optimize(opt.get(), z.data(), &cost) : NLOPT_MAXEVAL_REACHED;
  if (callback.error) std::rethrow_exception(callback.error);
  if (status == NLOPT_INVALID_ARGS && !nlopt_get_errmsg(opt.get())) {
    // NLopt says no more when an algorithm was left out of its build (StoGO and AGS are
    // optional there) or does not take problems of this kind.
    throw std::invalid_argument("NLopt rejected " + options_.algorithm +
                                " with INVALID_ARGS and no reason: this build of NLopt may "
                                "lack it (GD_STOGO*, GN_AGS are optional), or it does not "
                                "take a bound-constrained problem of " + std::to_string(n) +
                                " variables; another algorithm, e.g. LN_BOBYQA, will");
  }
  if (status == NLOPT_INVALID_ARGS) Check(status, opt.get(), options_.algorithm.c_str());

  Result result;
  const bool seen_better = !callback.best_x.empty() && callback.best < cost;
  if (seen_better) {
    result.x = callback.best_x;
  } else {
    result.x.resize(n);
    coordinates.FromSearch(z.data(), &result.x);
  }
  result.cost = seen_better ? callback.best : cost;
  result.evaluations = callback.evaluations;
  result.iterations = static_cast<int>(std::min<std::int64_t>(callback.evaluations, 2000000000));
  result.best_cost_history = std::move(callback.history);
  result.termination = nlopt_result_to_string(status);
  result.failed = status < 0;
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (options_.progress) options_.progress(result.evaluations, callback.best);
  return result;
}

}  // namespace frictune
