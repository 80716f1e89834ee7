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

// Writes the model into a JSON object as the fit JSON holds it: "model", the effect names
// in order (empty for the base model), and, when an effect has an option away from its
// default, "effect_options": effect name -> {option: value}, e.g.
// {"position-ripple": {"harmonics": 3}, "temperature": {"reference": 40}}.
void WriteModelJson(const FrictionModel& model, nlohmann::json* object);
// Reads them back from `object` ("effect_options" may be absent; a "model" entry may also
// be a specification with its options, "position-ripple:harmonics=3"). Throws
// std::invalid_argument naming `source` and the bad entry.
FrictionModel ReadModelJson(const nlohmann::json& object, const std::string& source);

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
