#include "frictune/identify/nlopt_identifier.h"

#include <nlopt.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "frictune/identify/initial_guess.h"
#include "frictune/identify/objective.h"
#include "frictune/identify/model_derivatives.h"

namespace frictune {
namespace {

nlopt_algorithm AlgorithmFromName(const std::string& name) {
  const nlopt_algorithm algorithm = nlopt_algorithm_from_string(name.c_str());
  if (static_cast<int>(algorithm) < 0 || algorithm >= NLOPT_NUM_ALGORITHMS) {
    throw std::invalid_argument("unknown NLopt algorithm '" + name +
                                "' (NLopt's names, e.g. LN_BOBYQA, LN_NELDERMEAD, LN_SBPLX, "
                                "LD_LBFGS, LD_SLSQP, GN_DIRECT_L, GN_CRS2_LM, GN_ISRES, "
                                "G_MLSL_LDS)");
  }
  return algorithm;
}

bool NeedsLocalOptimizer(const std::string& name) {
  return name.rfind("G_MLSL", 0) == 0 || name.rfind("AUGLAG", 0) == 0 ||
         name.rfind("GD_MLSL", 0) == 0 || name.rfind("GN_MLSL", 0) == 0;
}

struct OptDeleter {
  void operator()(nlopt_opt opt) const { nlopt_destroy(opt); }
};
using Opt = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, OptDeleter>;

// The cost as NLopt sees it: u holds the free parameters in the layout's search
// coordinates (ln vs for the Stribeck speeds). Anything thrown inside is caught here,
// recorded and turned into a forced stop, because an exception must not unwind through
// NLopt's C frames.
struct Callback {
  const ModelObjective* objective = nullptr;
  const ModelDerivatives* derivatives = nullptr;
  const ParameterLayout* layout = nullptr;
  std::vector<double> point;  // the full parameter vector, fixed entries as started
  std::vector<int> free;      // index into `point` of each u
  nlopt_opt opt = nullptr;    // the optimiser running, to stop it
  std::int64_t evaluations = 0;
  std::exception_ptr error;

  bool IsLog(int i) const { return (*layout)[i].scale == SearchScale::kLog; }

  void Decode(const double* u) {
    for (std::size_t k = 0; k < free.size(); ++k) {
      point[free[k]] = IsLog(free[k]) ? std::exp(u[k]) : u[k];
    }
  }

  double Evaluate(unsigned n, const double* u, double* gradient) {
    ++evaluations;
    Decode(u);
    if (!gradient) return objective->Cost(point.data());
    std::vector<double> full(point.size());
    const double cost = derivatives->CostAndGradient(point.data(), full.data());
    for (unsigned k = 0; k < n; ++k) {
      // Chain rule through p = exp(u) on a log scale.
      gradient[k] = full[free[k]] * (IsLog(free[k]) ? point[free[k]] : 1.0);
    }
    return cost;
  }

  static double Function(unsigned n, const double* u, double* gradient, void* data) {
    auto* self = static_cast<Callback*>(data);
    try {
      return self->Evaluate(n, u, gradient);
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

bool IsLocal(const std::string& name) {
  return name.rfind("LN_", 0) == 0 || name.rfind("LD_", 0) == 0;
}

// The budget applies to every algorithm; the tolerances only to local ones, because a
// global algorithm (DIRECT, CRS, ISRES, ...) stalling for a while is no sign of an optimum.
void SetStopping(nlopt_opt opt, const std::string& name, const NloptIdentifier::Options& options) {
  Check(nlopt_set_maxeval(opt, static_cast<int>(options.max_evaluations)), opt,
        "the evaluation budget");
  if (options.max_seconds > 0.0) {
    Check(nlopt_set_maxtime(opt, options.max_seconds), opt, "the time budget");
  }
  if (!IsLocal(name)) return;
  Check(nlopt_set_xtol_rel(opt, options.relative_x_tolerance), opt, "xtol_rel");
  Check(nlopt_set_ftol_rel(opt, options.relative_f_tolerance), opt, "ftol_rel");
}

}  // namespace

bool IsNloptAlgorithm(const std::string& name) {
  const nlopt_algorithm algorithm = nlopt_algorithm_from_string(name.c_str());
  return static_cast<int>(algorithm) >= 0 && algorithm < NLOPT_NUM_ALGORITHMS;
}

NloptIdentifier::NloptIdentifier(Options options) : options_(std::move(options)) {
  AlgorithmFromName(options_.algorithm);
  if (NeedsLocalOptimizer(options_.algorithm)) AlgorithmFromName(options_.local_algorithm);
  if (options_.max_evaluations < 1 || options_.max_evaluations > 2000000000) {
    throw std::invalid_argument("nlopt max_evaluations must be in [1, 2e9], while a value of " +
                                std::to_string(options_.max_evaluations) + " was detected");
  }
  if (!(options_.relative_x_tolerance >= 0.0) || !(options_.relative_f_tolerance >= 0.0) ||
      !(options_.max_seconds >= 0.0)) {
    throw std::invalid_argument("nlopt tolerances and max_seconds must be >= 0");
  }
}

Fit NloptIdentifier::Identify(const IdentifyProblem& problem) const {
  const ParameterLayout layout = problem.model.Layout(DataScale{});
  layout.Validate(problem.bounds);
  const ModelData& data = *problem.data;
  const ModelObjective objective(problem.model, data);
  const ModelDerivatives derivatives(problem.model, data);
  const auto started = std::chrono::steady_clock::now();

  Callback callback;
  callback.objective = &objective;
  callback.derivatives = &derivatives;
  callback.layout = &layout;
  callback.point = problem.start ? ClampToBounds(*problem.start, problem.bounds)
                                 : DataDerivedGuess(problem.model, data, problem.bounds);
  const std::vector<bool> fitted = FittedParameters(layout, data);
  for (int i = 0; i < layout.size(); ++i) {
    if (fitted[i]) callback.free.push_back(i);
  }
  const unsigned n = static_cast<unsigned>(callback.free.size());
  const std::vector<double> lower_all = layout.ToSearch(problem.bounds.lower);
  const std::vector<double> upper_all = layout.ToSearch(problem.bounds.upper);
  const std::vector<double> start_all = layout.ToSearch(callback.point);
  std::vector<double> lower(n), upper(n), u(n);
  for (unsigned k = 0; k < n; ++k) {
    const int i = callback.free[k];
    lower[k] = lower_all[i];
    upper[k] = upper_all[i];
    u[k] = std::min(std::max(start_all[i], lower[k]), upper[k]);
  }
  const double initial_cost = objective.Cost(callback.point.data());

  Opt opt(nlopt_create(AlgorithmFromName(options_.algorithm), n));
  Opt local;
  callback.opt = opt.get();
  nlopt_srand(options_.seed);
  Check(nlopt_set_lower_bounds(opt.get(), lower.data()), opt.get(), "the lower bounds");
  Check(nlopt_set_upper_bounds(opt.get(), upper.data()), opt.get(), "the upper bounds");
  Check(nlopt_set_min_objective(opt.get(), &Callback::Function, &callback), opt.get(),
        "the objective");
  SetStopping(opt.get(), options_.algorithm, options_);
  if (NeedsLocalOptimizer(options_.algorithm)) {
    local.reset(nlopt_create(AlgorithmFromName(options_.local_algorithm), n));
    SetStopping(local.get(), options_.local_algorithm, options_);
    Check(nlopt_set_local_optimizer(opt.get(), local.get()), opt.get(), "the local optimizer");
  }

  double cost = 0.0;
  const nlopt_result result = nlopt_optimize(opt.get(), u.data(), &cost);
  if (callback.error) std::rethrow_exception(callback.error);
  if (result == NLOPT_INVALID_ARGS) Check(result, opt.get(), options_.algorithm.c_str());

  callback.Decode(u.data());
  Fit fit = ScoredFit(problem, Name(), callback.point);
  FitStage stage;
  stage.method = Name();
  stage.termination = nlopt_result_to_string(result);
  if (NeedsLocalOptimizer(options_.algorithm)) stage.message = "local " + options_.local_algorithm;
  stage.evaluations = callback.evaluations;
  stage.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  stage.initial_cost = initial_cost;
  if (result < 0) fit.notes.push_back("NLopt stopped with " + stage.termination);
  stage.final_cost = fit.cost;
  RecordStage(stage, &fit);
  return fit;
}

}  // namespace frictune
