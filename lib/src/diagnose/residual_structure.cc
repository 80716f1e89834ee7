#include "frictune/diagnose/residual_structure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

#include "frictune/diagnose/position_structure.h"
#include "frictune/diagnose/serial_correlation.h"

namespace frictune {
namespace {

std::string UnitOf(const std::string& column) {
  if (column == "time") return "s";
  if (column == "position") return "rad";
  if (column == "temperature") return "degC";
  if (column == "load") return "kg";
  if (column == "acceleration") return "rad/s^2";
  return "";
}

// "0.01-0.08 rad/s", "-2.2 to -1.8 rad/s^2", "1.5 kg".
std::string Range(double low, double high, const std::string& unit) {
  const std::string suffix = unit.empty() ? "" : " " + unit;
  if (FormatNumber(low) == FormatNumber(high)) return FormatNumber(low) + suffix;
  return FormatNumber(low) + (low < 0.0 || high < 0.0 ? " to " : "-") + FormatNumber(high) + suffix;
}

SignalStructure Binned(const std::string& key, const std::string& signal, const std::string& unit,
                       const std::vector<double>& values, const std::vector<double>& residuals,
                       int bins, bool log_axis) {
  SignalStructure s;
  s.key = key;
  s.signal = signal;
  s.unit = unit;
  s.binned = BinResiduals(values, residuals, bins, log_axis);
  s.test = "F test of " + std::to_string(s.binned.bins.size()) + " binned means";
  s.statistic = s.binned.f_statistic;
  s.p_value = s.binned.p_value;
  return s;
}

}  // namespace

void StructureOptions::Validate() const {
  if (!(alpha > 0.0 && alpha < 1.0)) {
    throw std::invalid_argument("structure alpha must be in (0, 1), while " + FormatNumber(alpha) + " was given");
  }
  if (bins < 2) throw std::invalid_argument("structure bins must be >= 2, while " + std::to_string(bins) + " was given");
  if (shuffles < 1) {
    throw std::invalid_argument("structure shuffles must be >= 1, while " + std::to_string(shuffles) + " was given");
  }
}

std::string FormatNumber(double value, bool sign) {
  char text[32];
  std::snprintf(text, sizeof text, sign ? "%+.3g" : "%.3g", value);
  return text;
}

bool ResidualStructure::Any() const {
  return std::any_of(signals.begin(), signals.end(), [](const SignalStructure& s) { return s.significant; });
}

std::vector<std::string> ResidualStructure::Where() const {
  std::vector<std::string> where;
  for (const SignalStructure& s : signals) {
    if (s.significant) where.push_back(s.where);
  }
  return where;
}

const SignalStructure* ResidualStructure::Find(const std::string& key) const {
  for (const SignalStructure& s : signals) {
    if (s.key == key) return &s;
  }
  return nullptr;
}

ResidualStructure AnalyseResiduals(const Measurements& data, const std::vector<double>& residuals,
                                   const StructureOptions& options) {
  options.Validate();
  if (residuals.size() != data.size()) {
    throw std::invalid_argument("analysing " + std::to_string(residuals.size()) + " residuals of " +
                                std::to_string(data.size()) + " rows");
  }
  ResidualStructure result;
  for (int branch = 0; branch < 2; ++branch) {
    std::vector<double> speeds, branch_residuals;
    for (std::size_t i = 0; i < data.size(); ++i) {
      if ((data.speed[i] > 0.0) == (branch == 0)) {
        speeds.push_back(std::abs(data.speed[i]));
        branch_residuals.push_back(residuals[i]);
      }
    }
    if (speeds.size() < 3) continue;
    const std::string name = branch == 0 ? "positive" : "negative";
    result.signals.push_back(Binned(branch == 0 ? "speed_pos" : "speed_neg",
                                    "speed (" + name + " branch)", "rad/s", speeds,
                                    branch_residuals, options.bins, true));
  }
  for (const auto& [column, values] : data.signals) {
    const auto [low, high] = std::minmax_element(values.begin(), values.end());
    if (values.empty() || *low == *high) continue;  // a constant signal explains nothing
    result.signals.push_back(Binned(column, column, UnitOf(column), values, residuals, options.bins, false));
  }
  const auto position = data.signals.find("position");
  const bool periodic = position != data.signals.end() && result.Find("position");
  const auto time = data.signals.find("time");
  const bool ordered = time != data.signals.end() && result.Find("time");
  const int tests = static_cast<int>(result.signals.size()) + periodic + ordered;
  result.alpha_per_test = options.alpha / std::max(1, tests);

  if (periodic) {
    const PositionStructure p = TestPositionPeriodicity(position->second, residuals, options.shuffles,
                                                        result.alpha_per_test, options.seed);
    SignalStructure s;
    s.key = "position_period";
    s.signal = "position (periodogram)";
    s.unit = "rad";
    s.test = "permutation test of the periodogram peak (" + std::to_string(p.shuffles) + " shuffles)";
    s.statistic = p.explained;
    s.p_value = p.p_value;
    s.period = p.period;
    s.amplitude = p.amplitude;
    s.where = "residual periodic in position, period " + FormatNumber(p.period) + " rad, amplitude " +
              FormatNumber(p.amplitude) + " N*m";
    result.signals.push_back(s);
  }
  if (ordered) {
    std::vector<std::size_t> order(data.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return time->second[a] < time->second[b]; });
    std::vector<double> in_time(data.size());
    for (std::size_t i = 0; i < order.size(); ++i) in_time[i] = residuals[order[i]];
    const SerialCorrelation lb = LjungBox(in_time);
    SignalStructure s;
    s.key = "time_order";
    s.signal = "time order";
    s.test = "Ljung-Box, " + std::to_string(lb.lags) + " lags";
    s.statistic = lb.q;
    s.p_value = lb.p_value;
    s.lag1 = lb.lag1;
    s.where = "residuals correlated along time (lag-1 autocorrelation " + FormatNumber(lb.lag1) + ")";
    result.signals.push_back(s);
  }
  for (SignalStructure& s : result.signals) {
    s.significant = s.p_value < result.alpha_per_test;
    if (!s.significant || s.binned.bins.empty()) continue;
    const BiasRegion region = LargestBias(s.binned);
    s.where = "residual " + FormatNumber(region.mean, true) + " N*m for " +
              Range(region.low, region.high, s.unit);
    if (s.key == "speed_pos" || s.key == "speed_neg") {
      s.where += std::string(" on the ") + (s.key == "speed_pos" ? "positive" : "negative") + " branch";
    } else {
      s.where += " of " + s.signal;
    }
  }
  return result;
}

}  // namespace frictune
