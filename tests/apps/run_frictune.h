#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace frictune::testing {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs the frictune command (FRICTUNE_CLI) with `arguments` through the shell.
inline CommandResult Frictune(const std::string& arguments) {
  const std::string command = std::string(FRICTUNE_CLI) + " " + arguments + " 2>&1";
  CommandResult run;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) run.output += buffer.data();
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

}  // namespace frictune::testing
