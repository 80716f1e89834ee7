#include "frictune/identify/model_data.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "frictune/data/csv_reader.h"
#include "frictune/data/csv_text.h"
#include "frictune/data/differentiate.h"
#include "frictune/data/nearest_names.h"
#include "frictune/data/parse_number.h"
#include "frictune/friction/effects/temperature.h"
#include "frictune/identify/inertia_estimate.h"
#include "frictune/identify/position_period.h"
#include "frictune/identify/objective.h"
#include "frictune/identify/separable_identifier.h"

namespace frictune {
namespace {

const std::vector<double>* Signal(const Measurements& data, const std::string& name) {
  const auto found = data.signals.find(name);
  return found == data.signals.end() ? nullptr : &found->second;
}

std::string ColumnsPresent(const Measurements& data) {
  std::string columns = "speed, torque";
  for (const auto& [name, values] : data.signals) columns += ", " + name;
  return columns;
}

// True when `data` has a column of the '|' alternatives in `columns`.
bool HasColumn(const Measurements& data, const std::string& columns) {
  for (const std::string& column : SplitText(columns, '|')) {
    if (Signal(data, column)) return true;
  }
  return false;
}

std::string Readable(const std::string& columns) {
  std::string text = columns;
  const auto bar = text.find('|');
  if (bar != std::string::npos) text = text.substr(0, bar) + "' or '" + text.substr(bar + 1);
  return "'" + text + "'";
}

// The file line of row `row` (0, which ThrowDataError leaves out, for data built in
// memory).
int LineOf(const Measurements& data, std::size_t row) {
  return row < data.line.size() ? data.line[row] : 0;
}

void CheckIncreasing(const Measurements& data, const std::vector<double>& time,
                     const std::string& effect) {
  for (std::size_t i = 1; i < time.size(); ++i) {
    if (!(time[i] > time[i - 1])) {
      ThrowDataError(data.source, LineOf(data, i), 0,
                     effect + " needs a time-ordered log, but time does not increase here (" +
                         std::to_string(time[i]) + " s after " + std::to_string(time[i - 1]) +
                         " s)");
    }
  }
}

// The acceleration the inertia effect reads: the `acceleration` column, or `speed`
// differentiated over `time` (which throws std::invalid_argument unless time increases
// over at least 3 rows); empty when the data have neither column.
std::vector<double> AccelerationOf(const Measurements& data) {
  if (const auto* a = Signal(data, "acceleration")) return *a;
  if (const auto* t = Signal(data, "time")) return SmoothDerivative(*t, data.speed);
  return {};
}

// A temperature at or below absolute zero is no reading in degC (often a logger's code for
// a missing value, such as -999).
void CheckTemperatures(const Measurements& data) {
  const std::vector<double>& temperature = *Signal(data, "temperature");
  for (std::size_t i = 0; i < temperature.size(); ++i) {
    if (!(temperature[i] > effects::Temperature::kAbsoluteZero)) {
      char value[32];
      std::snprintf(value, sizeof value, "%g", temperature[i]);
      ThrowDataError(data.source, LineOf(data, i), 0,
                     std::string("temperature ") + value +
                         " degC is at or below absolute zero (" +
                         effects::Temperature::AbsoluteZeroText() +
                         " degC): the column is read in degC, and a logger's code for a "
                         "missing value must be removed");
    }
  }
}

}  // namespace

void CheckModelInputs(const Measurements& data, const FrictionModel& model) {
  for (const Effect& effect : model.effects()) {
    for (const std::string& columns : InfoOf(effect.kind).columns) {
      if (!HasColumn(data, columns)) {
        std::vector<std::string> present;
        for (const auto& [name, values] : data.signals) present.push_back(name);
        const std::string misspelt = MisspeltColumn(SplitText(columns, '|'), present);
        throw DataError(data.source + ": effect " + InfoOf(effect.kind).name + " needs the " +
                        Readable(columns) + " column, which the data lack (columns: " +
                        ColumnsPresent(data) + (misspelt.empty() ? "" : "; " + misspelt) +
                        ")");
      }
    }
  }
  if (model.Has(EffectKind::kTemperature)) CheckTemperatures(data);
  if (model.IsDynamic()) CheckIncreasing(data, *Signal(data, "time"), "lugre");
  if (model.Has(EffectKind::kInertia) && !Signal(data, "acceleration")) {
    CheckIncreasing(data, *Signal(data, "time"), "inertia (differentiating speed over time)");
  }
}

ModelData PrepareModelData(const Measurements& data, const FrictionModel& model) {
  CheckModelInputs(data, model);
  ModelData prepared;
  prepared.source = data.source;
  prepared.torque = data.torque;
  prepared.samples.resize(data.size());
  const auto fill = [&](const char* name, double FrictionSample::*field, bool* has) {
    const std::vector<double>* values = Signal(data, name);
    *has = values != nullptr;
    if (!values) return;
    for (std::size_t i = 0; i < data.size(); ++i) prepared.samples[i].*field = (*values)[i];
  };
  for (std::size_t i = 0; i < data.size(); ++i) prepared.samples[i].speed = data.speed[i];
  fill("time", &FrictionSample::time, &prepared.has_time);
  fill("position", &FrictionSample::position, &prepared.has_position);
  fill("temperature", &FrictionSample::temperature, &prepared.has_temperature);
  fill("load", &FrictionSample::load, &prepared.has_load);
  fill("acceleration", &FrictionSample::acceleration, &prepared.has_acceleration);
  if (model.Has(EffectKind::kInertia) && !prepared.has_acceleration) {
    const std::vector<double> acceleration = AccelerationOf(data);
    for (std::size_t i = 0; i < data.size(); ++i) prepared.samples[i].acceleration = acceleration[i];
    prepared.has_acceleration = true;
  }
  return prepared;
}

DataScale ScaleOf(const Measurements& data) {
  DataScale scale;
  scale.torque = data.MaxAbsTorque() > 0.0 ? data.MaxAbsTorque() : 1.0;
  scale.min_speed = data.MinAbsSpeed() > 0.0 ? data.MinAbsSpeed() : 0.01;
  scale.max_speed = data.MaxAbsSpeed() > 0.0 ? data.MaxAbsSpeed() : 1.0;
  if (const auto* t = Signal(data, "temperature"); t && !t->empty()) {
    const auto [low, high] = std::minmax_element(t->begin(), t->end());
    scale.temperature_span = *high - *low;
    double sum = 0.0;
    for (double value : *t) sum += value;
    scale.temperature_mean = sum / static_cast<double>(t->size());
  }
  if (const auto* m = Signal(data, "load")) {
    for (double value : *m) scale.max_load = std::max(scale.max_load, std::abs(value));
  }
  std::vector<double> acceleration;
  try {
    acceleration = AccelerationOf(data);
  } catch (const std::invalid_argument&) {
    // Not a time-ordered log: the inertia effect will say so when it is asked for.
  }
  if (!acceleration.empty()) {
    for (double value : acceleration) scale.max_acceleration = std::max(scale.max_acceleration, std::abs(value));
    const InertiaEstimate inertia = EstimateInertia(data.speed, acceleration, data.torque);
    scale.inertia_estimate = inertia.value;
    scale.inertia_standard_error = inertia.standard_error;
  }
  if (const auto* x = Signal(data, "position"); x && !x->empty()) {
    const auto [low, high] = std::minmax_element(x->begin(), x->end());
    scale.position_span = *high - *low;
    // The period the ripple is searched around: the strongest in the base model's
    // residual (the exact separable fit, so that no Stribeck shape is mistaken for it).
    if (scale.position_span > 0.0 && data.CountPositive() + data.CountNegative() >= 16) {
      try {
        const FrictionModel base;
        const ParameterLayout layout = base.Layout(scale);
        const ModelData prepared = PrepareModelData(data, base);
        IdentifyProblem problem;
        problem.data = &prepared;
        problem.model = base;
        problem.bounds = layout.DefaultBounds();
        const Fit fit = SeparableIdentifier(SeparableIdentifier::Options{}).Identify(problem);
        const std::vector<double> residual = ModelResiduals(base, fit.params, prepared);
        scale.position_period = FindPositionPeriod(*x, residual).period;
      } catch (const std::invalid_argument&) {
        // Too few speeds for the base model: the ripple keeps its wide default box.
      }
    }
  }
  return scale;
}

ApplicableEffects EffectsApplicableTo(const Measurements& data) {
  ApplicableEffects result;
  for (const EffectInfo& info : EffectLibrary()) {
    std::string missing;
    for (const std::string& columns : info.columns) {
      if (!HasColumn(data, columns)) missing = columns;
    }
    if (missing.empty()) {
      Effect effect;
      effect.kind = info.kind;
      result.effects.push_back(effect);
    } else {
      result.skipped.push_back(info.name + ": needs the " + Readable(missing) + " column");
    }
  }
  return result;
}

}  // namespace frictune
