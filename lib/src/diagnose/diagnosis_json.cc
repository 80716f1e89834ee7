#include "frictune/diagnose/diagnosis_json.h"

#include <cmath>
#include <stdexcept>

#include "frictune/friction/model_json.h"

namespace frictune {
namespace {

// NaN and infinity are not JSON: they become null.
nlohmann::json Number(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

nlohmann::json ScoreToJson(const ModelScore& score) {
  nlohmann::json json;
  WriteModelJson(score.fit.model, &json);
  json["description"] = score.fit.model.Description();
  json["method"] = score.method;
  json["rms"] = score.rms;
  json["held_out_rms"] = score.held_out_rms;
  json["aicc"] = Number(score.aicc);
  json["bic"] = score.bic;
  json["parameter_count"] = score.parameters;
  nlohmann::json params = nlohmann::json::object();
  nlohmann::json parameters = nlohmann::json::array();
  for (int i = 0; i < score.fit.layout.size(); ++i) {
    const ParameterSpec& spec = score.fit.layout[i];
    params[spec.name] = score.fit.identified[i] ? nlohmann::json(score.fit.params[i]) : nlohmann::json();
    nlohmann::json p = {{"name", spec.name}, {"value", score.fit.params[i]}, {"unit", spec.unit}};
    if (score.fit.uncertainty) {
      const ParameterUncertainty& u = score.fit.uncertainty->parameters[i];
      p["well_identified"] = u.well_identified;
      p["standard_error"] = Number(u.standard_error);
      p["ci95"] = u.well_identified ? nlohmann::json{u.lower, u.upper} : nlohmann::json();
      p["reason"] = u.reason.empty() ? nlohmann::json() : nlohmann::json(u.reason);
      p["note"] = u.note.empty() ? nlohmann::json() : nlohmann::json(u.note);
    }
    parameters.push_back(p);
  }
  json["params"] = params;
  json["parameters"] = parameters;
  return json;
}

nlohmann::json StructureToJson(const ResidualStructure& structure) {
  nlohmann::json tests = nlohmann::json::array();
  for (const SignalStructure& s : structure.signals) {
    nlohmann::json t = {{"key", s.key},           {"signal", s.signal},
                        {"unit", s.unit},         {"test", s.test},
                        {"statistic", Number(s.statistic)}, {"p_value", s.p_value},
                        {"significant", s.significant},
                        {"where", s.significant ? nlohmann::json(s.where) : nlohmann::json()}};
    if (!s.binned.bins.empty()) {
      nlohmann::json bins = {{"low", nlohmann::json::array()},    {"high", nlohmann::json::array()},
                             {"center", nlohmann::json::array()}, {"count", nlohmann::json::array()},
                             {"mean", nlohmann::json::array()}};
      for (const ResidualBin& b : s.binned.bins) {
        bins["low"].push_back(b.low);
        bins["high"].push_back(b.high);
        bins["center"].push_back(b.center);
        bins["count"].push_back(b.count);
        bins["mean"].push_back(b.mean);
      }
      t["bins"] = bins;
      t["explained"] = s.binned.explained;
    }
    if (s.key == "position_period") {
      t["period"] = s.period;
      t["amplitude"] = s.amplitude;
    }
    if (s.key == "time_order") t["lag1"] = s.lag1;
    tests.push_back(t);
  }
  return {{"alpha_per_test", structure.alpha_per_test}, {"any", structure.Any()}, {"tests", tests}};
}

}  // namespace

nlohmann::json DiagnosisToJson(const Diagnosis& d) {
  nlohmann::json json;
  json["data"] = d.source;
  json["rows"] = d.rows;
  json["folds"] = d.folds_scheme;
  json["base"] = ScoreToJson(d.current);
  json["structure"] = StructureToJson(d.structure);
  json["candidates"] = nlohmann::json::array();
  for (const CandidateResult& c : d.candidates) {
    nlohmann::json j = ScoreToJson(c.score);
    j["effect"] = c.name;
    j["delta_bic"] = c.delta_bic;
    j["delta_aicc"] = Number(c.delta_aicc);
    j["held_out_gain"] = c.held_out_gain;
    j["identified"] = c.identified;
    j["targets"] = c.targets;
    j["targets_cleared"] = c.targets_cleared ? nlohmann::json(*c.targets_cleared) : nlohmann::json();
    j["cleared_with"] = c.cleared_with ? nlohmann::json(*c.cleared_with) : nlohmann::json();
    j["qualifies"] = c.qualifies;
    j["verdict"] = c.verdict;
    if (c.structure) j["structure"] = StructureToJson(*c.structure);
    json["candidates"].push_back(j);
  }
  json["skipped"] = d.skipped;
  json["missing_effect"] = d.missing_effect ? nlohmann::json(*d.missing_effect) : nlohmann::json();
  json["indistinguishable"] = d.indistinguishable;
  json["after"] = {{"description", d.model_after.Description()},
                   {"rms", d.rms_after},
                   {"held_out_rms", d.held_out_rms_after},
                   {"structure", StructureToJson(d.structure_after)}};
  WriteModelJson(d.model_after, &json["after"]);
  json["failing_regions"] = nlohmann::json::array();
  for (const Diagnosis::RegionError& r : d.failing_regions) {
    json["failing_regions"].push_back(
        {{"where", r.where}, {"rows", r.rows}, {"rms_before", r.rms_before}, {"rms_after", r.rms_after}});
  }
  json["remaining_structure"] = d.remaining_structure;
  json["remaining"] = d.structure_after.Where();
  json["unexplained"] = d.unexplained;
  json["notes"] = d.notes;
  return json;
}

nlohmann::json DiagnosisStepsToJson(const std::vector<Diagnosis>& steps) {
  if (steps.empty()) throw std::invalid_argument("a diagnosis of no steps");
  nlohmann::json json = DiagnosisToJson(steps.front());
  json["steps"] = nlohmann::json::array();
  json["missing_effects"] = nlohmann::json::array();
  for (const Diagnosis& d : steps) {
    json["steps"].push_back(DiagnosisToJson(d));
    if (d.missing_effect) json["missing_effects"].push_back(*d.missing_effect);
  }
  WriteModelJson(steps.back().model_after, &json);
  json["remaining_structure"] = steps.back().remaining_structure;
  return json;
}

}  // namespace frictune
