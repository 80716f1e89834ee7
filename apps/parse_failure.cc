#include "parse_failure.h"

#include <algorithm>
#include <regex>
#include <vector>

#include "frictune/data/nearest_names.h"

namespace frictune::cli {
namespace {

// The options through which commands take effects (identify and compare
// --add, diagnose and batch --model, generate --effect).
constexpr const char* kEffectOptions[] = {"--add", "--model", "--effect"};

// "a", "a and b", "a, b and c".
std::string AndList(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? " and " : ", ";
    text += names[i];
  }
  return text;
}

// The long options of `command` without their dashes.
std::vector<std::string> LongOptions(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::Option* option : command.get_options()) {
    for (const std::string& name : option->get_lnames()) names.push_back(name);
  }
  return names;
}

// Whether `command` has the option `typed`, long (--name) or short (-n).
bool HasOption(const CLI::App& command, const std::string& typed) {
  return command.get_option_no_throw(typed) != nullptr;
}

std::vector<const CLI::App*> Commands(const CLI::App& top) {
  return top.get_subcommands([](const CLI::App*) { return true; });
}

// What is wrong with the unknown option `typed` of `command`.
std::string UnknownOption(const CLI::App& top, const CLI::App& command, const std::string& path,
                          const std::string& typed) {
  std::string message = path + " has no option " + typed;
  // A long option may be a slip for another; a one-letter one (-z) is not compared.
  if (typed.rfind("--", 0) == 0) {
    const std::string suggestion = DidYouMean(typed.substr(2), LongOptions(command), "--");
    if (!suggestion.empty()) return message + "; " + suggestion;
  }
  const bool effects = std::find(std::begin(kEffectOptions), std::end(kEffectOptions), typed) !=
                       std::end(kEffectOptions);
  for (const char* own : kEffectOptions) {
    if (effects && HasOption(command, own)) return message + "; it takes effects with " + own;
  }
  if (&command != &top && HasOption(top, typed)) {
    return message + " (" + typed + " goes before the command: frictune " + typed + ")";
  }
  std::vector<std::string> owners;
  for (const CLI::App* other : Commands(top)) {
    if (other != &command && HasOption(*other, typed)) owners.push_back(other->get_name());
  }
  if (!owners.empty()) message += " (" + typed + " is an option of " + AndList(owners) + ")";
  return message;
}

// What is wrong with the argument `typed` that `command` did not expect.
std::string UnexpectedArgument(const CLI::App& command, const std::string& path,
                               const std::string& typed) {
  std::vector<std::string> positionals;
  for (const CLI::Option* option : command.get_options()) {
    if (!option->nonpositional()) positionals.push_back(option->get_name());
  }
  return "unexpected argument '" + typed + "': " + path + " takes " +
         (positionals.empty() ? "options only" : AndList(positionals) + " and options");
}

// CLI11's count of an option's values in words: "--method: 1 required TEXT missing"
// becomes "--method needs a value (TEXT)", "--json: At Most 1 required but received 2"
// "--json takes one value, while 2 were given". Other messages are kept as they are.
std::string ValueCount(const std::string& message) {
  static const std::regex missing("(-[^:]+): 1 required (.+) missing");
  static const std::regex too_many("(-[^:]+): At Most 1 required but received ([0-9]+)");
  std::smatch match;
  if (std::regex_match(message, match, missing)) {
    return match.str(1) + " needs a value (" + match.str(2) + ")";
  }
  if (std::regex_match(message, match, too_many)) {
    return match.str(1) + " takes one value, while " + match.str(2) + " were given";
  }
  return message;
}

}  // namespace

std::string ParseFailureMessage(const CLI::App* app, const CLI::Error& error) {
  const CLI::App* command = app;
  std::string path = "frictune";
  while (!command->get_subcommands().empty()) {
    command = command->get_subcommands().front();
    path += " " + command->get_name();
  }
  // The arguments no option or command took, in the order given. CLI11 throws for them
  // once the rest has parsed, but a missing command is found first.
  const std::vector<std::string> extras = app->remaining(true);
  const bool extra = dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr ||
                     (command == app && dynamic_cast<const CLI::RequiredError*>(&error));
  std::string message = dynamic_cast<const CLI::ArgumentMismatch*>(&error)
                            ? ValueCount(error.what())
                            : std::string(error.what());
  if (extra && !extras.empty() && extras.front().rfind('-', 0) == 0) {
    const std::string& first = extras.front();
    message = UnknownOption(*app, *command, path, first.substr(0, first.find('=')));
  } else if (extra && command != app && !extras.empty()) {
    message = UnexpectedArgument(*command, path, extras.front());
  } else if (extra && command == app) {
    std::vector<std::string> names;
    for (const CLI::App* other : Commands(*app)) names.push_back(other->get_name());
    if (extras.empty()) {
      message = "no command given; the commands are " + AndList(names);
    } else {
      const std::string suggestion = DidYouMean(extras.front(), names);
      message = "'" + extras.front() + "' is not a frictune command; " +
                (suggestion.empty() ? "the commands are " + AndList(names) : suggestion);
    }
  }
  const std::string help =
      command == app ? "Run 'frictune --help' for the commands."
                     : "Run '" + path + " --help' for its options.";
  return "error: " + message + "\n" + help + "\n";
}

}  // namespace frictune::cli
