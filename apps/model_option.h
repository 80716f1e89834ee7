#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "frictune/friction/friction_model.h"

namespace frictune::cli {

// The model of `--model`: "base", "+quadratic-viscous+position-ripple:harmonics=3",
// "base+temperature" or a comma list "quadratic-viscous,temperature". Throws
// std::invalid_argument naming a bad effect.
FrictionModel ParseModel(const std::string& text);

// Adds `--model` (the model a diagnosis starts from, checked while parsing).
CLI::Option* AddModelOption(CLI::App& command, std::string* model);

}  // namespace frictune::cli
