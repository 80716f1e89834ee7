#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace frictune::cli {

// The message for a command line refused while parsing, which main gives CLI11 as its
// failure message: "error: " and what is wrong, then the --help to run. A misspelt
// option or command is named with the nearest ones ("error: frictune identify has no
// option --methd; did you mean --method?", "error: 'identfy' is not a frictune command;
// did you mean identify?"); an option of another command says whose it is, and an
// effects option of another command names this command's own (diagnose takes --model,
// identify --add, generate --effect). A missing or repeated value is said in words
// ("--method needs a value (TEXT)"). `app` is the top-level command.
std::string ParseFailureMessage(const CLI::App* app, const CLI::Error& error);

}  // namespace frictune::cli
