#include "frictune/friction/parameter_layout.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "frictune/data/nearest_names.h"
#include "frictune/data/parse_number.h"

namespace frictune {
namespace {

double ParseBound(const std::string& text, const std::string& assignment) {
  double value = 0.0;
  if (ParseNumber(text, &value) != NumberParse::kOk) {
    throw std::invalid_argument("bound '" + assignment + "': '" + text +
                                "' is not a finite number");
  }
  return value;
}

}  // namespace

bool ParameterBounds::Contains(const std::vector<double>& params) const {
  if (params.size() != lower.size()) return false;
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (!(params[i] >= lower[i] && params[i] <= upper[i])) return false;
  }
  return true;
}

ParameterLayout::ParameterLayout(std::vector<ParameterSpec> specs) : specs_(std::move(specs)) {}

std::vector<std::string> ParameterLayout::Names() const {
  std::vector<std::string> names;
  for (const auto& spec : specs_) names.push_back(spec.name);
  return names;
}

bool ParameterLayout::Has(const std::string& name) const {
  for (const auto& spec : specs_) {
    if (spec.name == name) return true;
  }
  return false;
}

int ParameterLayout::IndexOf(const std::string& name) const {
  for (int i = 0; i < size(); ++i) {
    if (specs_[i].name == name) return i;
  }
  const std::vector<std::string> names = Names();
  const std::string suggestion = DidYouMean(name, names);
  throw std::invalid_argument("unknown parameter '" + name + "' (" +
                              (suggestion.empty() ? "" : suggestion + " ") + "this model has " +
                              JoinText(names, ", ") + ")");
}

ParameterBounds ParameterLayout::DefaultBounds() const {
  ParameterBounds bounds;
  for (const auto& spec : specs_) {
    bounds.lower.push_back(spec.lower);
    bounds.upper.push_back(spec.upper);
  }
  return bounds;
}

std::vector<double> ParameterLayout::InitialPoint(const ParameterBounds& bounds) const {
  std::vector<double> point(specs_.size());
  for (int i = 0; i < size(); ++i) {
    const double lower = bounds.lower[i], upper = bounds.upper[i];
    if (std::isfinite(specs_[i].initial)) {
      point[i] = std::clamp(specs_[i].initial, lower, upper);
    } else if (specs_[i].scale == SearchScale::kLog) {
      point[i] = std::sqrt(lower * upper);
    } else {
      point[i] = 0.5 * (lower + upper);
    }
  }
  return point;
}

void ParameterLayout::Validate(const ParameterBounds& bounds) const {
  if (bounds.lower.size() != specs_.size() || bounds.upper.size() != specs_.size()) {
    throw std::invalid_argument("the bounds have " + std::to_string(bounds.lower.size()) +
                                " entries for a model of " + std::to_string(specs_.size()) +
                                " parameters");
  }
  for (int i = 0; i < size(); ++i) {
    const ParameterSpec& spec = specs_[i];
    const double lower = bounds.lower[i], upper = bounds.upper[i];
    std::ostringstream message;
    if (!(std::isfinite(lower) && std::isfinite(upper) && lower < upper)) {
      message << "bounds of " << spec.name << " must be finite with lower < upper, while ["
              << lower << ", " << upper << "] was given";
      throw std::invalid_argument(message.str());
    }
    if (spec.scale == SearchScale::kLog && !(lower > 0.0)) {
      message << "lower bound of " << spec.name << " must be > 0 (" << spec.meaning
              << ", searched on a log scale), while " << lower << " was given";
      throw std::invalid_argument(message.str());
    }
    if (lower < spec.minimum || (spec.minimum_excluded && lower == spec.minimum)) {
      message << "lower bound of " << spec.name << " must be "
              << (spec.minimum_excluded ? "> " : ">= ") << spec.minimum << " ("
              << spec.meaning << "), while " << lower << " was given";
      throw std::invalid_argument(message.str());
    }
  }
}

void CheckValue(const ParameterSpec& spec, double value) {
  const bool excluded = spec.minimum_excluded || spec.scale == SearchScale::kLog;
  const double minimum =
      spec.scale == SearchScale::kLog ? std::max(spec.minimum, 0.0) : spec.minimum;
  if (std::isfinite(value) && (excluded ? value > minimum : value >= minimum)) return;
  std::ostringstream message;
  message << "parameter " << spec.name << " (" << spec.meaning << ") must be ";
  if (minimum > -1e300) message << (excluded ? "> " : ">= ") << minimum << " and ";
  message << "finite, while " << value << " was given";
  throw std::invalid_argument(message.str());
}

void ParameterLayout::ValidateValues(const std::vector<double>& params) const {
  for (int i = 0; i < size(); ++i) CheckValue(specs_[i], params[i]);
}

void ParameterLayout::ApplyBound(const std::string& assignment, ParameterBounds* bounds) const {
  const auto equals = assignment.find('=');
  const auto colon = assignment.find(':', equals == std::string::npos ? 0 : equals);
  if (equals == std::string::npos || colon == std::string::npos) {
    throw std::invalid_argument("bound '" + assignment +
                                "' is not of the form NAME=LOWER:UPPER, e.g. vs_pos=0.01:2");
  }
  const int i = IndexOf(assignment.substr(0, equals));
  bounds->lower[i] = ParseBound(assignment.substr(equals + 1, colon - equals - 1), assignment);
  bounds->upper[i] = ParseBound(assignment.substr(colon + 1), assignment);
}

std::vector<bool> ParameterLayout::LogScaled() const {
  std::vector<bool> log(specs_.size());
  for (int i = 0; i < size(); ++i) log[i] = specs_[i].scale == SearchScale::kLog;
  return log;
}

bool ParameterLayout::HasShared() const {
  for (const auto& spec : specs_) {
    if (spec.group == ParameterGroup::kShared) return true;
  }
  return false;
}

std::vector<int> ParameterLayout::CostBlocks() const {
  std::vector<int> blocks;
  const bool shared = HasShared();
  for (const auto& spec : specs_) {
    blocks.push_back(shared || spec.group == ParameterGroup::kPositive ? 0 : 1);
  }
  return blocks;
}

}  // namespace frictune
