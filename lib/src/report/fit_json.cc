#include "frictune/report/fit_json.h"

#include "frictune/friction/model_json.h"

#include <cmath>
#include <stdexcept>

namespace frictune {
namespace {

// NaN (a value the method did not produce) as null.
nlohmann::json Number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json StagesToJson(const std::vector<FitStage>& stages) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& stage : stages) {
    list.push_back({{"method", stage.method},
                    {"termination", stage.termination},
                    {"message", stage.message},
                    {"iterations", stage.iterations},
                    {"evaluations", stage.evaluations},
                    {"seconds", stage.seconds},
                    {"objective", stage.objective},
                    {"initial_cost", Number(stage.initial_cost)},
                    {"final_cost", Number(stage.final_cost)}});
  }
  return list;
}

nlohmann::json UncertaintyToJson(const FitUncertainty& uncertainty, const ParameterLayout& layout) {
  nlohmann::json parameters = nlohmann::json::object();
  for (int i = 0; i < layout.size(); ++i) {
    const ParameterUncertainty& u = uncertainty.parameters.at(i);
    nlohmann::json entry = {{"well_identified", u.well_identified},
                            {"standard_error", Number(u.standard_error)}};
    if (u.well_identified) {
      entry["ci95"] = {u.lower, u.upper};
      if (!u.note.empty()) entry["note"] = u.note;
    } else {
      entry["ci95"] = nullptr;
      entry["reason"] = u.reason;
    }
    parameters[layout[i].name] = entry;
  }
  return {{"residual_variance", uncertainty.residual_variance},
          {"degrees_of_freedom", uncertainty.degrees_of_freedom},
          {"t_quantile", uncertainty.t_quantile},
          {"parameters", parameters}};
}

}  // namespace

nlohmann::json FitToJson(const Fit& fit) {
  nlohmann::json params = nlohmann::json::object();
  nlohmann::json units = nlohmann::json::object();
  nlohmann::json bounds = nlohmann::json::object();
  for (int i = 0; i < fit.layout.size(); ++i) {
    const std::string& name = fit.layout[i].name;
    params[name] = fit.identified[i] ? nlohmann::json(fit.params[i]) : nlohmann::json(nullptr);
    units[name] = fit.layout[i].unit;
    bounds[name] = {fit.bounds.lower.at(i), fit.bounds.upper.at(i)};
  }
  nlohmann::json json = {
      {"method", fit.method},
      {"params", params},          {"cost", fit.cost},
      {"rms", fit.rms},            {"evaluations", fit.evaluations},
      {"seconds", fit.seconds},    {"units", units},
      {"bounds", bounds},          {"samples", fit.samples},
      {"iterations", fit.iterations}, {"termination", fit.termination},
      {"notes", fit.notes},        {"stages", StagesToJson(fit.stages)},
  };
  WriteModelJson(fit.model, &json);
  if (fit.uncertainty) json["uncertainty"] = UncertaintyToJson(*fit.uncertainty, fit.layout);
  return json;
}

}  // namespace frictune
