#include "frictune/tune/variables.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "frictune/data/parse_number.h"

namespace frictune {
namespace {

double* NumericField(std::vector<ConfigField>& fields, const std::string& key) {
  for (ConfigField& field : fields) {
    if (field.key != key) continue;
    if (double* const* target = std::get_if<double*>(&field.target)) return *target;
    throw std::invalid_argument("tuned variable " + key + " is not a real-valued setting");
  }
  throw std::invalid_argument("tuned variable " + key +
                              " is not a configuration key (see data/picking_manipulator.json)");
}

TunedVariable Variable(const std::string& name, const std::string& key, double lower,
                       double upper, bool log) {
  return {name, key, lower, upper, log};
}

double ParseBound(const std::string& item, const std::string& text) {
  double value = 0.0;
  if (ParseNumber(text, &value) != NumberParse::kOk) {
    throw std::invalid_argument("tuned variable '" + item + "': '" + text +
                                "' is not a finite number");
  }
  return value;
}

}  // namespace

double TunedVariable::ToSearch(double value) const { return log ? std::log10(value) : value; }
double TunedVariable::FromSearch(double u) const { return log ? std::pow(10.0, u) : u; }

void TunedVariable::Validate() const {
  if (!(std::isfinite(lower) && std::isfinite(upper) && lower < upper && (!log || lower > 0.0))) {
    std::ostringstream message;
    message << "tuned variable " << name << " (" << key << ") needs finite bounds with lower < upper"
            << (log ? " and lower > 0 (log scale)" : "") << ", while [" << lower << ", " << upper
            << "] was given";
    throw std::invalid_argument(message.str());
  }
}

std::vector<TunedVariable> ControllerVariables(const std::string& controller) {
  const auto delta = [](const std::string& kind) {
    return Variable("delta", kind + ".boundary_layer", 1e-3, 0.5, true);
  };
  const auto gain = [](const std::string& kind) {
    return Variable("switching_gain", kind + ".switching_gain", 0.1, 200.0, true);
  };
  if (controller == "anftsm") {
    return {Variable("k", "anftsm.k", 0.1, 500.0, true),
            Variable("k1", "anftsm.k1", 1.0, 5000.0, true),
            Variable("k2", "anftsm.k2", 0.3, 100.0, true),
            Variable("gamma", "anftsm.gamma", 10.0, 1e7, true),
            delta("anftsm"),
            Variable("a1", "anftsm.a1", 1.2, 3.0, false),
            Variable("a2", "anftsm.a2", 1.05, 1.95, false),
            Variable("eta", "anftsm.eta", 0.01, 20.0, true)};
  }
  if (controller == "smc") {
    return {Variable("lambda", "smc.lambda", 0.5, 200.0, true),
            Variable("k", "smc.k", 0.1, 500.0, true), gain("smc"), delta("smc")};
  }
  if (controller == "tsm") {
    return {Variable("alpha", "tsm.alpha", 0.5, 200.0, true), gain("tsm"), delta("tsm")};
  }
  if (controller == "ntsm") {
    return {Variable("beta", "ntsm.beta", 0.5, 200.0, true), gain("ntsm"), delta("ntsm")};
  }
  if (controller == "pid") {
    return {Variable("kp", "pid.kp", 10.0, 1e5, true), Variable("ki", "pid.ki", 1.0, 1e6, true),
            Variable("kd", "pid.kd", 1.0, 2000.0, true)};
  }
  throw std::invalid_argument("controller must be one of anftsm, smc, tsm, ntsm, pid, while '" +
                              controller + "' was given");
}

std::vector<TunedVariable> DefaultVariables(const std::string& controller) {
  std::vector<TunedVariable> variables = ControllerVariables(controller);
  if (controller == "anftsm") variables.resize(5);  // a1, a2 and eta are optional
  return variables;
}

std::vector<TunedVariable> ParseVariables(const std::string& list, const std::string& controller) {
  const std::vector<TunedVariable> known = ControllerVariables(controller);
  std::vector<TunedVariable> variables;
  SimulationConfig probe;
  std::vector<ConfigField> fields = ConfigFields(probe);
  for (const std::string& item : SplitText(list, ',')) {
    const std::vector<std::string> parts = SplitText(item, ':');
    TunedVariable variable;
    if (parts.size() == 1) {
      const auto found = std::find_if(known.begin(), known.end(),
                                      [&item](const TunedVariable& v) { return v.name == item; });
      if (found == known.end()) {
        std::string names;
        for (const TunedVariable& v : known) names += (names.empty() ? "" : ", ") + v.name;
        throw std::invalid_argument("tuned variable '" + item + "' is not one of " + controller +
                                    "'s (" + names + ") nor KEY:LOWER:UPPER[:log]");
      }
      variable = *found;
    } else if (parts.size() == 3 || (parts.size() == 4 && parts[3] == "log")) {
      variable = Variable(parts[0], parts[0], ParseBound(item, parts[1]), ParseBound(item, parts[2]),
                          parts.size() == 4);
      NumericField(fields, variable.key);
      // Another controller's gain changes nothing of the run of this one.
      const std::string section = variable.key.substr(0, variable.key.find('.'));
      for (const char* other : {"anftsm", "smc", "tsm", "ntsm", "pid"}) {
        if (section == other && section != controller) {
          throw std::invalid_argument("tuned variable " + variable.key + " is a gain of " + other +
                                      ", while the controller tuned is " + controller +
                                      ": it would change nothing");
        }
      }
    } else {
      throw std::invalid_argument("tuned variable '" + item +
                                  "' must be a name or KEY:LOWER:UPPER[:log]");
    }
    variable.Validate();
    for (const TunedVariable& other : variables) {
      if (other.key == variable.key) {
        throw std::invalid_argument("tuned variable " + variable.key + " is listed twice");
      }
    }
    variables.push_back(variable);
  }
  if (variables.empty()) throw std::invalid_argument("no tuned variables given");
  return variables;
}

std::vector<double> ReadVariables(const std::vector<TunedVariable>& variables,
                                  const SimulationConfig& config) {
  SimulationConfig copy = config;
  std::vector<ConfigField> fields = ConfigFields(copy);
  std::vector<double> values;
  for (const TunedVariable& v : variables) {
    values.push_back(std::clamp(*NumericField(fields, v.key), v.lower, v.upper));
  }
  return values;
}

void WriteVariables(const std::vector<TunedVariable>& variables, const std::vector<double>& values,
                    SimulationConfig* config) {
  std::vector<ConfigField> fields = ConfigFields(*config);
  for (std::size_t i = 0; i < variables.size(); ++i) {
    *NumericField(fields, variables[i].key) = values.at(i);
  }
}

}  // namespace frictune
