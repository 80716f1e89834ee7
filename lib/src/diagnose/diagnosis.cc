#include "frictune/diagnose/diagnosis.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "frictune/data/csv_reader.h"
#include "frictune/data/differentiate.h"
#include "frictune/diagnose/lugre_start.h"
#include "frictune/identify/bounds.h"
#include "frictune/identify/identifier.h"
#include "frictune/identify/separable_identifier.h"

#include "../optimize/worker_team.h"

namespace frictune {
namespace {

// The residual structure each effect is meant to remove (ResidualStructure keys).
std::vector<std::string> TargetsOf(EffectKind kind) {
  switch (kind) {
    case EffectKind::kStribeckExponent:
    case EffectKind::kQuadraticViscous:
      return {"speed_pos", "speed_neg"};
    case EffectKind::kPositionRipple:
      return {"position", "position_period"};
    case EffectKind::kTemperature:
      return {"temperature"};
    case EffectKind::kLoadDependent:
      return {"load"};
    case EffectKind::kInertia:
      return {"acceleration"};
    case EffectKind::kLugre:
      return {"time_order"};
  }
  return {};
}

// The signal whose drift an effect follows, when it could be confused with a drift in time.
std::string DriftSignalOf(EffectKind kind) {
  if (kind == EffectKind::kTemperature) return "temperature";
  if (kind == EffectKind::kLoadDependent) return "load";
  return "";
}

std::vector<double> Ranks(const std::vector<double>& values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<double> ranks(values.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j < order.size() && values[order[j]] == values[order[i]]) ++j;
    for (std::size_t k = i; k < j; ++k) ranks[order[k]] = 0.5 * (i + j - 1);  // ties share a rank
    i = j;
  }
  return ranks;
}

// Spearman's rank correlation: Pearson's of the ranks.
double RankCorrelation(const std::vector<double>& a, const std::vector<double>& b) {
  const std::vector<double> ra = Ranks(a), rb = Ranks(b);
  const double n = static_cast<double>(a.size());
  const double ma = std::accumulate(ra.begin(), ra.end(), 0.0) / n;
  const double mb = std::accumulate(rb.begin(), rb.end(), 0.0) / n;
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (ra[i] - ma) * (rb[i] - mb);
    saa += (ra[i] - ma) * (ra[i] - ma);
    sbb += (rb[i] - mb) * (rb[i] - mb);
  }
  return saa > 0.0 && sbb > 0.0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

// Rule 3: the new effect's parameters are identified. Sets `why` when they are not.
bool EffectIdentified(const ModelScore& score, const FrictionModel& current, std::string* why) {
  const std::vector<std::string> old_names = current.ParameterNames();
  const ParameterLayout& layout = score.fit.layout;
  const FitUncertainty& u = *score.fit.uncertainty;
  bool away_from_neutral = false, any_neutral = false;
  for (int i = 0; i < layout.size(); ++i) {
    if (std::find(old_names.begin(), old_names.end(), layout[i].name) != old_names.end()) continue;
    const ParameterUncertainty& p = u.parameters[i];
    if (!p.well_identified) {
      if (!score.fit.identified[i]) continue;  // a branch without data
      *why = layout[i].name + " is poorly identified: " + p.reason;
      return false;
    }
    const double neutral = layout[i].initial;
    if (!std::isfinite(neutral)) continue;
    any_neutral = true;
    if (neutral < p.lower || neutral > p.upper) away_from_neutral = true;
  }
  if (any_neutral && !away_from_neutral) {
    *why = "every 95 % interval of its parameters holds the no-effect value";
    return false;
  }
  return true;
}

// Fits a model with LuGre from the best of FindLugreStart's starts; `static_fit` is the
// fit of the model without LuGre.
ModelScore ScoreWithLugre(const ModelData& data, const FrictionModel& model, const DataScale& scale,
                          const Fit& static_fit, const CrossValidationFolds& folds) {
  const ParameterBounds bounds = DefaultBounds(model, scale);
  const LugreStart start = FindLugreStart(data, model, scale, bounds, static_fit);
  ModelScore score = ScoreModel(data, model, bounds, &start.params, folds);
  score.method = "ceres from the best LuGre start (" + start.method + ", on " + std::to_string(start.rows) +
                 " rows)";
  return score;
}

// Fits the current model, by the separable solver and, given a `start` (a fit of this
// model already found), Ceres from there, keeping the lower J_e. Where the separable
// solver does not apply (LuGre) the fit starts from the exact fit of the model without it
// (ScoreWithLugre).
ModelScore ScoreCurrent(const ModelData& data, const FrictionModel& model, const DataScale& scale,
                        const CrossValidationFolds& folds, const std::vector<double>* start) {
  if (SeparableInapplicability(model).empty()) {
    return ScoreModel(data, model, DefaultBounds(model, scale), start, folds);
  }
  std::vector<Effect> static_effects;
  for (const Effect& e : model.effects()) {
    if (e.kind != EffectKind::kLugre) static_effects.push_back(e);
  }
  FrictionModel base(static_effects);
  base.AdaptTo(scale);
  IdentifyProblem problem;
  problem.data = &data;
  problem.model = base;
  problem.bounds = DefaultBounds(base, scale);
  const Fit seed = SeparableIdentifier(SeparableIdentifier::Options{}).Identify(problem);
  return ScoreWithLugre(data, model, scale, seed, folds);
}

// The rows of a binned test's signal inside [low, high] (a branch's rows for speed).
std::vector<std::size_t> RowsIn(const Measurements& data, const std::string& key, double low, double high) {
  std::vector<std::size_t> rows;
  const bool speed = key == "speed_pos" || key == "speed_neg";
  const std::vector<double>* values = speed ? &data.speed : &data.signals.at(key);
  for (std::size_t i = 0; i < data.size(); ++i) {
    double v = (*values)[i];
    if (speed) {
      if ((v > 0.0) != (key == "speed_pos")) continue;
      v = std::abs(v);
    }
    if (v >= low && v <= high) rows.push_back(i);
  }
  return rows;
}

double RmsOf(const std::vector<double>& residuals, const std::vector<std::size_t>& rows) {
  double sum = 0.0;
  for (std::size_t i : rows) sum += residuals[i] * residuals[i];
  return rows.empty() ? 0.0 : std::sqrt(sum / rows.size());
}

std::string Percent(double share) { return FormatNumber(100.0 * share) + " %"; }

// Where one of `targets` is significant in `structure` ("" when none is).
std::string RemainingTarget(const ResidualStructure& structure, const std::vector<std::string>& targets) {
  std::string remaining;
  for (const std::string& key : targets) {
    const SignalStructure* s = structure.Find(key);
    if (s && s->significant) remaining = s->where;
  }
  return remaining;
}

// The verdict of a candidate that meets rules 1-3, up to its structure.
std::string Qualifies(const CandidateResult& c) {
  return "held-out RMS falls by " + Percent(c.held_out_gain) + " and BIC by " + FormatNumber(c.delta_bic) +
         "; parameters identified";
}

// Rule 4 beside a partner: whether the structure `c` targets is gone from the residuals
// of the current model with both `c` and `partner` added, the pair's BIC lower by
// bic_margin than each of theirs alone. The pair starts from both candidates' fits.
bool ClearedBeside(const Measurements& data, const FrictionModel& current, const DataScale& scale,
                   const CandidateResult& c, const CandidateResult& partner, const DiagnoseOptions& options) {
  FrictionModel pair = current.With(c.effect).With(partner.effect);
  pair.AdaptTo(scale);
  ModelScore score;
  try {
    const ModelData pair_data = PrepareModelData(data, pair);
    const ParameterBounds bounds = DefaultBounds(pair, scale);
    const std::vector<double> start = SeededStart(pair, scale, bounds, c.score.fit, &partner.score.fit);
    score = ScoreInSample(pair_data, pair, bounds, &start);
  } catch (const std::invalid_argument&) {
    return false;  // the two do not fit together on these data: no partner
  }
  if (std::min(partner.score.bic, c.score.bic) - score.bic < options.bic_margin) return false;
  return RemainingTarget(AnalyseResiduals(data, score.residuals, options.structure), c.targets).empty();
}

// "falls by X" or, for a negative fall, "rises by -X": a verdict never asks its reader to
// read a negative fall.
template <typename Format>
std::string FallOf(double fall, Format format) {
  return fall >= 0.0 ? "falls by " + format(fall) : "rises by " + format(-fall);
}

// `effect` added to `current` (`candidate_model`, adapted to the data's scale), fitted,
// cross-validated and judged by rules 1-4 against the current model's `score`. Throws
// std::invalid_argument where the effect cannot be fitted on these data.
CandidateResult ScoreCandidate(const Measurements& data, const FrictionModel& current, const ModelScore& score,
                               const Effect& effect, const FrictionModel& candidate_model, const DataScale& scale,
                               const CrossValidationFolds& folds, const DiagnoseOptions& options) {
  CandidateResult c;
  c.effect = effect;
  c.name = EffectSpecification(effect);
  c.targets = TargetsOf(effect.kind);
  const ModelData candidate_data = PrepareModelData(data, candidate_model);
  if (effect.kind == EffectKind::kLugre) {
    c.score = ScoreWithLugre(candidate_data, candidate_model, scale, score.fit, folds);
  } else {
    const ParameterBounds bounds = DefaultBounds(candidate_model, scale);
    const std::vector<double> start = SeededStart(candidate_model, scale, bounds, score.fit);
    c.score = ScoreModel(candidate_data, candidate_model, bounds, &start, folds);
  }
  c.delta_bic = score.bic - c.score.bic;
  c.delta_aicc = score.aicc - c.score.aicc;
  c.held_out_gain = 1.0 - c.score.held_out_rms / score.held_out_rms;
  std::string why;
  c.identified = EffectIdentified(c.score, current, &why);
  if (c.delta_bic < options.bic_margin) {
    c.verdict = "BIC " + FallOf(c.delta_bic, [](double x) { return FormatNumber(x); }) + "; it must fall by " +
                FormatNumber(options.bic_margin) + " or more";
  } else if (c.held_out_gain < options.held_out_margin) {
    c.verdict = "held-out RMS " + FallOf(c.held_out_gain, Percent) + "; it must fall by " +
                Percent(options.held_out_margin) + " or more";
  } else if (!c.identified) {
    c.verdict = why;
  } else {
    c.structure = AnalyseResiduals(data, c.score.residuals, options.structure);
    const std::string remaining = RemainingTarget(*c.structure, c.targets);
    c.targets_cleared = remaining.empty();
    c.qualifies = remaining.empty();
    c.verdict = c.qualifies ? Qualifies(c) + "; its structure is gone" : "the structure it targets remains: " + remaining;
  }
  return c;
}

}  // namespace

void DiagnoseOptions::Validate() const {
  if (folds < 2) throw std::invalid_argument("folds must be >= 2, while " + std::to_string(folds) + " was given");
  if (!(bic_margin > 0.0)) {
    throw std::invalid_argument("bic_margin must be > 0, while " + FormatNumber(bic_margin) + " was given");
  }
  if (!(held_out_margin >= 0.0 && held_out_margin < 1.0)) {
    throw std::invalid_argument("held_out_margin must be in [0, 1), while " + FormatNumber(held_out_margin) +
                                " was given");
  }
  if (!(time_confound > 0.0 && time_confound <= 1.0)) {
    throw std::invalid_argument("time_confound must be in (0, 1], while " + FormatNumber(time_confound) +
                                " was given");
  }
  if (threads < 0) {
    throw std::invalid_argument("threads must be >= 0, while " + std::to_string(threads) + " was given");
  }
  structure.Validate();
}

Measurements WithAcceleration(const Measurements& data) {
  Measurements result = data;
  const auto time = data.signals.find("time");
  if (time == data.signals.end() || data.signals.count("acceleration") || data.size() < 3) return result;
  try {
    result.signals["acceleration"] = SmoothDerivative(time->second, data.speed);
  } catch (const std::invalid_argument&) {
    // Time that does not increase: not a log to differentiate; inertia says so if asked.
  }
  return result;
}

Diagnosis Diagnose(const Measurements& raw, const FrictionModel& model, const DiagnoseOptions& options,
                   const std::vector<double>* start) {
  options.Validate();
  const Measurements data = WithAcceleration(raw);
  Diagnosis result;
  result.source = data.source;
  result.rows = data.size();
  CheckIdentifiable(data, &result.notes);
  const DataScale scale = ScaleOf(data);
  FrictionModel current = model;
  current.AdaptTo(scale);
  const ModelData prepared = PrepareModelData(data, current);
  const CrossValidationFolds folds = MakeFolds(prepared, options.folds);
  result.folds_scheme = folds.scheme;
  result.current = ScoreCurrent(prepared, current, scale, folds, start);
  result.structure = AnalyseResiduals(data, result.current.residuals, options.structure);

  const ApplicableEffects applicable = EffectsApplicableTo(data);
  result.skipped = applicable.skipped;
  // Each effect not in the model yet: skipped (why) or a candidate, in the library's order.
  struct Trial {
    Effect effect;
    FrictionModel model;
    std::string skipped;
    CandidateResult candidate;
  };
  std::vector<Trial> trials;
  for (const Effect& effect : applicable.effects) {
    if (current.Has(effect.kind)) continue;
    Trial trial{effect, current.With(effect), "", {}};
    trial.model.AdaptTo(scale);
    const ParameterLayout layout = trial.model.Layout(scale);
    for (const ParameterSpec& spec : layout.specs()) {
      const auto signal = data.signals.find(spec.needs_variation_of);
      if (signal == data.signals.end() || signal->second.empty()) continue;
      const auto [low, high] = std::minmax_element(signal->second.begin(), signal->second.end());
      if (*low == *high) trial.skipped = InfoOf(effect.kind).name + ": the data hold a single " + spec.needs_variation_of;
    }
    trials.push_back(std::move(trial));
  }
  // The candidates' fits are independent, so they run on threads of their own. The two
  // with a search of their own, LuGre's start and the ripple's period, take the longest
  // and go first, so that neither starts last.
  std::vector<Trial*> to_fit;
  for (Trial& trial : trials) {
    if (trial.skipped.empty()) to_fit.push_back(&trial);
  }
  std::stable_partition(to_fit.begin(), to_fit.end(), [](const Trial* t) {
    return t->effect.kind == EffectKind::kLugre || t->effect.kind == EffectKind::kPositionRipple;
  });
  const int threads = internal::ThreadCount(options.threads);
  internal::RunEach(threads, static_cast<int>(to_fit.size()), [&](int n) {
    Trial& trial = *to_fit[n];
    try {
      trial.candidate = ScoreCandidate(data, current, result.current, trial.effect, trial.model, scale, folds, options);
    } catch (const std::invalid_argument& error) {
      trial.skipped = InfoOf(trial.effect.kind).name + ": " + error.what();
    }
  });
  for (Trial& trial : trials) {
    if (trial.skipped.empty()) {
      result.candidates.push_back(std::move(trial.candidate));
    } else {
      result.skipped.push_back(std::move(trial.skipped));
    }
  }
  std::stable_sort(result.candidates.begin(), result.candidates.end(),
                   [](const CandidateResult& a, const CandidateResult& b) {
                     return a.score.held_out_rms < b.score.held_out_rms;
                   });
  // Rule 4 beside a partner. On a time-ordered log position, acceleration, temperature
  // and time move with speed, so the structure that a second missing effect leaves shows
  // against the first one's signal. A candidate that meets rules 1-3 and whose targeted
  // structure is gone once one other candidate is fitted beside it, each of the two
  // lowering BIC by bic_margin against the other alone, qualifies too; the partner is
  // tried in the next step, from the model with this one added. Candidates are taken best
  // first up to the first that qualifies, the only one that can be named. The partners
  // are tried one after the other, since the search stops at the first that clears it: a
  // later one fitted at the same time (LuGre's pair the slowest) would only be waited for.
  for (CandidateResult& c : result.candidates) {
    if (c.qualifies) break;
    if (!c.targets_cleared) continue;  // rules 1-3 do not hold
    for (const CandidateResult& partner : result.candidates) {
      if (&partner == &c || !ClearedBeside(data, current, scale, c, partner, options)) continue;
      c.cleared_with = partner.name;
      c.qualifies = true;
      c.verdict = Qualifies(c) + "; its structure is gone with " + partner.name + " beside it";
      break;
    }
    if (c.qualifies) break;
  }

  const auto best = std::find_if(result.candidates.begin(), result.candidates.end(),
                                 [](const CandidateResult& c) { return c.qualifies; });
  result.model_after = current;
  result.rms_after = result.current.rms;
  result.held_out_rms_after = result.current.held_out_rms;
  result.structure_after = result.structure;
  if (best != result.candidates.end()) {
    for (const CandidateResult& other : result.candidates) {
      if (&other == &*best || other.delta_bic < options.bic_margin ||
          other.held_out_gain < options.held_out_margin || !other.identified) {
        continue;
      }
      if (std::abs(other.score.bic - best->score.bic) < options.bic_margin) {
        if (result.indistinguishable.empty()) result.indistinguishable.push_back(best->name);
        result.indistinguishable.push_back(other.name);
      }
    }
    // A candidate that predicts the held-out rows clearly better, though it fails a rule,
    // is evidence against naming the best qualifying one.
    for (auto other = result.candidates.begin(); other != best; ++other) {
      if (other->score.held_out_rms < (1.0 - options.held_out_margin) * best->score.held_out_rms) {
        if (result.indistinguishable.empty()) result.indistinguishable.push_back(best->name);
        result.indistinguishable.push_back(other->name);
        result.notes.push_back(other->name + " predicts the held-out rows better than " + best->name + " (" +
                               FormatNumber(other->score.held_out_rms) + " against " +
                               FormatNumber(best->score.held_out_rms) + " N*m) but " + other->verdict);
      }
    }
    const std::string drift = DriftSignalOf(best->effect.kind);
    const auto time = data.signals.find("time");
    if (!drift.empty() && time != data.signals.end()) {
      const double rho = RankCorrelation(data.signals.at(drift), time->second);
      if (std::abs(rho) >= options.time_confound) {
        if (result.indistinguishable.empty()) result.indistinguishable.push_back(best->name);
        result.indistinguishable.push_back("a drift in time (not in the library)");
        result.notes.push_back(drift + " moves monotonically with time (rank correlation " +
                               FormatNumber(rho) + "): a drift in time would fit as well as " + best->name);
      }
    }
    if (result.indistinguishable.empty()) {
      result.missing_effect = best->name;
      result.model_after = best->score.fit.model;
      if (best->cleared_with) {
        result.notes.push_back(best->name + "'s structure is gone only with " + *best->cleared_with +
                               " beside it: " + *best->cleared_with + " may be missing too; a diagnosis of " +
                               result.model_after.Description() + " tests it");
      }
      result.params_after = best->score.fit.params;
      result.rms_after = best->score.rms;
      result.held_out_rms_after = best->score.held_out_rms;
      result.structure_after = *best->structure;
    }
  }
  const std::vector<double>& after = result.missing_effect ? best->score.residuals : result.current.residuals;
  for (const SignalStructure& s : result.structure.signals) {
    if (!s.significant || s.binned.bins.empty()) continue;
    const BiasRegion region = LargestBias(s.binned);
    const std::vector<std::size_t> rows = RowsIn(data, s.key, region.low, region.high);
    result.failing_regions.push_back({s.where, static_cast<int>(rows.size()),
                                      RmsOf(result.current.residuals, rows), RmsOf(after, rows)});
  }
  result.remaining_structure = result.structure_after.Any();
  if (best == result.candidates.end()) result.unexplained = result.structure.Where();
  return result;
}

std::vector<Diagnosis> DiagnoseUntilComplete(const Measurements& data, const FrictionModel& model,
                                             const DiagnoseOptions& options,
                                             const std::function<void(const Diagnosis&)>& step) {
  std::vector<Diagnosis> steps;
  FrictionModel current = model;
  std::vector<double> start;  // the fit of `current` that the step before found
  while (true) {
    steps.push_back(Diagnose(data, current, options, start.empty() ? nullptr : &start));
    if (step) step(steps.back());
    if (!steps.back().missing_effect) break;
    current = steps.back().model_after;
    start = steps.back().params_after;
  }
  return steps;
}

}  // namespace frictune
