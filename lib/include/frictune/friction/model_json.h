#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "frictune/friction/friction_model.h"

namespace frictune {

// A friction model with values for its parameters: what a fit file holds, and what the
// plant and `generate` are given.
struct ParameterizedModel {
  FrictionModel model;
  std::vector<double> params;          // in the model's layout order
  std::vector<std::string> notes;      // what was assumed while reading, one sentence each
};

// The model as the fit JSON's "model": the effect specifications in order
// (EffectSpecification, e.g. "position-ripple:harmonics=3"); empty for the base model.
nlohmann::json ModelToJson(const FrictionModel& model);
// Reads that list back; throws std::invalid_argument naming `source` and the bad entry.
FrictionModel ModelFromJson(const nlohmann::json& list, const std::string& source);

// Reads a model and its parameters from an identify JSON object (its "model" and
// "params") or from a plain object of name -> value (the base model, or the base model
// and every effect whose parameters it names). Every parameter of the model must be
// present. A branch the fit left unidentified (all its parameters null, as a one-branch
// sweep gives) mirrors the other branch, with a note saying so. Throws
// std::invalid_argument naming `source` and the missing or bad key.
ParameterizedModel ParameterizedModelFromJson(const nlohmann::json& json,
                                              const std::string& source);

// Reads and parses a JSON file; throws std::invalid_argument naming the file.
nlohmann::json ReadJsonFile(const std::string& path);

// The paper's Table 2 (preset "paper-table2") on the base model.
ParameterizedModel PaperTable2Model();

}  // namespace frictune
