#include "frictune/report/curves_json.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "frictune/friction/stribeck.h"

namespace frictune {
namespace {

// Grid points per branch: the Stribeck dip is a few grid steps wide at the smallest
// speeds even when the data span three decades.
constexpr int kCurvePoints = 200;

// The one place a report evaluates the fitted model.
double ModelTorque(const Fit& fit, double speed) {
  return StribeckTorque(fit.params.data(), speed);
}

// The model on a logarithmic grid from half the branch's smallest |speed| to a little past
// its largest, ascending in speed; empty without rows in the branch.
nlohmann::json BranchCurve(const Fit& fit, const Measurements& data, double direction) {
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
    for (double v : speed) torque.push_back(ModelTorque(fit, v));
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
  std::vector<double> residual(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    residual[i] = data.torque[i] - ModelTorque(fit, data.speed[i]);  // eq. (28)
  }
  (*fit_json)["parameter_names"] = StribeckParameters::Names();
  (*fit_json)["cost_history"] = fit.cost_history;
  (*fit_json)["curves"] = {{"residual", residual},
                           {"positive", BranchCurve(fit, data, 1.0)},
                           {"negative", BranchCurve(fit, data, -1.0)}};
}

}  // namespace frictune
