#include "parse_failure.h"

#include <algorithm>
#include <numeric>
#include <regex>
#include <vector>

namespace frictune::cli {
namespace {

// The options through which commands take effects (identify and compare
// --add, diagnose and batch --model, generate --effect).
constexpr const char* kEffectOptions[] = {"--add", "--model", "--effect"};

// Levenshtein distance: the fewest insertions, deletions and substitutions of one
// character that turn `a` into `b`.
std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({above + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// The long option names (--name) or command names that `typed` may be a slip for: those
// it begins (of three letters or more), else the nearest within one edit for a name of up
// to four letters, two for a longer one. A one-letter option (-z) gets none.
std::vector<std::string> Nearest(const std::string& typed, const std::vector<std::string>& names) {
  const std::size_t dashes = std::min(typed.find_first_not_of('-'), typed.size());
  const std::size_t letters = typed.size() - dashes;
  std::vector<std::string> nearest;
  if (dashes == 1) return nearest;
  for (const std::string& name : names) {
    if (letters >= 3 && name.size() > typed.size() && name.rfind(typed, 0) == 0) {
      nearest.push_back(name);
    }
  }
  if (!nearest.empty()) return nearest;
  std::size_t best = letters <= 4 ? 1 : 2;
  for (const std::string& name : names) {
    const std::size_t distance = EditDistance(typed, name);
    if (distance > best) continue;
    if (distance < best) nearest.clear();
    best = distance;
    nearest.push_back(name);
  }
  return nearest;
}

// "a", "a or b", "a, b or c" (`last` "and" for "a, b and c").
std::string List(const std::vector<std::string>& names, const char* last = "or") {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? std::string(" ") + last + " " : ", ";
    text += names[i];
  }
  return text;
}

// The long options of `command` as typed, --name.
std::vector<std::string> LongOptions(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::Option* option : command.get_options()) {
    for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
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
  const std::vector<std::string> nearest = Nearest(typed, LongOptions(command));
  if (!nearest.empty()) return message + "; did you mean " + List(nearest) + "?";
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
  if (!owners.empty()) message += " (" + typed + " is an option of " + List(owners, "and") + ")";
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
         (positionals.empty() ? "options only" : List(positionals, "and") + " and options");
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
  } else if (extra) {
    std::vector<std::string> names;
    for (const CLI::App* other : Commands(*app)) names.push_back(other->get_name());
    if (extras.empty()) {
      message = "no command given; the commands are " + List(names, "and");
    } else {
      const std::vector<std::string> nearest = Nearest(extras.front(), names);
      message = "'" + extras.front() + "' is not a frictune command; " +
                (nearest.empty() ? "the commands are " + List(names, "and")
                                 : "did you mean " + List(nearest) + "?");
    }
  }
  const std::string help =
      command == app ? "Run 'frictune --help' for the commands."
                     : "Run '" + path + " --help' for its options.";
  return "error: " + message + "\n" + help + "\n";
}

}  // namespace frictune::cli
