#include "frictune/report/curves_json.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "frictune/identify/model_data.h"
#include "frictune/identify/objective.h"

namespace frictune {
namespace {

// Grid points per branch: the Stribeck dip is a few grid steps wide at the smallest
// speeds even when the data span three decades.
constexpr int kCurvePoints = 200;

double Mean(const Measurements& data, const char* signal) {
  const auto found = data.signals.find(signal);
  if (found == data.signals.end() || found->second.empty()) return 0.0;
  double sum = 0.0;
  for (double value : found->second) sum += value;
  return sum / static_cast<double>(found->second.size());
}

// The steady curve against speed that a report draws: the fitted model without the terms
// that do not depend on speed (a position ripple, the inertia term), at the data's mean
// temperature and payload, LuGre at its steady state.
struct SpeedCurve {
  FrictionModel model;
  std::vector<double> params;
  FrictionSample sample;

  SpeedCurve(const Fit& fit, const Measurements& data) {
    std::vector<Effect> kept;
    for (const Effect& effect : fit.model.effects()) {
      if (effect.kind != EffectKind::kPositionRipple && effect.kind != EffectKind::kInertia) {
        kept.push_back(effect);
      }
    }
    model = FrictionModel(kept);
    for (const std::string& name : model.ParameterNames()) params.push_back(fit.Param(name));
    sample.temperature = Mean(data, "temperature");
    sample.load = Mean(data, "load");
  }
  // The one place a report evaluates the fitted model against speed.
  double Torque(double speed) {
    sample.speed = speed;
    return model.Torque(params.data(), sample);
  }
};

// The model on a logarithmic grid from half the branch's smallest |speed| to a little past
// its largest, ascending in speed; empty without rows in the branch.
nlohmann::json BranchCurve(SpeedCurve& curve, const Measurements& data, double direction) {
  double smallest = std::numeric_limits<double>::infinity(), largest = 0.0;
  for (double v : data.speed) {
    if (v * direction <= 0.0) continue;
    smallest = std::min(smallest, std::abs(v));
    largest = std::max(largest, std::abs(v));
  }
  std::vector<double> speed, torque;
  if (largest > 0.0) {
    const double from = std::log(0.5 * smallest), to = std::log(1.05 * largest);
    for (int i = 0; i < kCurvePoints; ++i) {
      const double magnitude = std::exp(from + (to - from) * i / (kCurvePoints - 1));
      speed.push_back(direction * magnitude);
    }
    if (direction < 0.0) std::reverse(speed.begin(), speed.end());
    for (double v : speed) torque.push_back(curve.Torque(v));
  }
  return {{"speed", speed}, {"torque", torque}};
}

}  // namespace

nlohmann::json MeasurementsJson(const Measurements& data) {
  nlohmann::json json = {{"speed", data.speed},
                         {"torque", data.torque},
                         {"mean_abs_torque", data.MeanAbsTorque()}};
  for (const auto& [name, values] : data.signals) json[name] = values;
  return json;
}

void AddFitCurves(const Fit& fit, const Measurements& data, nlohmann::json* fit_json) {
  // eq. (28) at every row, of the whole model with its effects.
  const std::vector<double> residual =
      ModelResiduals(fit.model, fit.params, PrepareModelData(data, fit.model));
  SpeedCurve curve(fit, data);
  (*fit_json)["parameter_names"] = fit.layout.Names();
  (*fit_json)["cost_history"] = fit.cost_history;
  (*fit_json)["curves"] = {{"residual", residual},
                           {"positive", BranchCurve(curve, data, 1.0)},
                           {"negative", BranchCurve(curve, data, -1.0)}};
}

void AddDiagnosisCurves(const Diagnosis& d, const Measurements& data, nlohmann::json* json) {
  auto model_torque = [&data](const std::vector<double>& residuals) {
    std::vector<double> torque(data.size());
    for (std::size_t i = 0; i < data.size(); ++i) torque[i] = data.torque[i] - residuals[i];
    return torque;
  };
  (*json)["measurements"] = MeasurementsJson(data);
  (*json)["base"]["residuals"] = d.current.residuals;
  (*json)["base"]["model_torque"] = model_torque(d.current.residuals);
  (*json)["best"] = nullptr;
  for (std::size_t c = 0; c < d.candidates.size(); ++c) {
    const CandidateResult& candidate = d.candidates[c];
    (*json)["candidates"][c]["ic"] = candidate.score.bic;
    if (d.missing_effect && candidate.name == *d.missing_effect) {
      (*json)["best"] = {{"effect", candidate.name},
                         {"rms", candidate.score.rms},
                         {"residuals", candidate.score.residuals},
                         {"model_torque", model_torque(candidate.score.residuals)}};
    }
  }
  nlohmann::json bins = nlohmann::json::array();
  for (const SignalStructure& s : d.structure.signals) {
    if (!s.significant || s.binned.bins.empty()) continue;
    const ResidualBin* worst = &s.binned.bins.front();
    for (const ResidualBin& bin : s.binned.bins) {
      if (std::abs(bin.mean) > std::abs(worst->mean)) worst = &bin;
    }
    const bool speed = s.key == "speed_pos" || s.key == "speed_neg";
    const double sign = s.key == "speed_neg" ? -1.0 : 1.0;
    const double from = speed ? sign * worst->low : worst->low;
    const double to = speed ? sign * worst->high : worst->high;
    bins.push_back({{"signal", speed ? "speed" : s.key},
                    {"from", std::min(from, to)},
                    {"to", std::max(from, to)}});
  }
  (*json)["failing_bins"] = bins;
}

}  // namespace frictune
