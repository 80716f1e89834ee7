// frictune: identify friction of electromechanical joints, diagnose the model, and
// simulate and tune the joint's position controller.

#include <iostream>
#include <new>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "command.h"
#include "parse_failure.h"
#include "frictune/report/run_info.h"

int main(int argc, char** argv) {
  CLI::App app{
      "frictune: identify, diagnose and compensate friction in electromechanical joints.\n"
      "Run 'frictune COMMAND --help' for the options of one command."};
  app.require_subcommand(1);
  app.failure_message(frictune::cli::ParseFailureMessage);
  app.set_version_flag("--version", std::string("frictune ") + frictune::FrictuneVersion());

  frictune::cli::Runner runner;
  frictune::cli::AddIdentifyCommand(app, &runner);
  frictune::cli::AddCompareCommand(app, &runner);
  frictune::cli::AddDiagnoseCommand(app, &runner);
  frictune::cli::AddGenerateCommand(app, &runner);
  frictune::cli::AddEffectsCommand(app, &runner);
  frictune::cli::AddTuneCommand(app, &runner);
  frictune::cli::AddSimulateCommand(app, &runner);
  frictune::cli::AddReportCommand(app, &runner);
  frictune::cli::AddBatchCommand(app, &runner);
  frictune::cli::AddMergeCommand(app, &runner);
  frictune::cli::SetCommandLine(argc, argv);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : 2;
  }
  try {
    return runner();
  } catch (const frictune::cli::UsageError& error) {
    std::cerr << "error: " << error.what() << '\n';
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory: the run needs more memory than this process may "
                 "take (a shorter or smaller run, or a higher memory limit, will do)\n";
    return 1;
  } catch (const std::exception& error) {
    std::cerr << "error: " << error.what() << '\n';
    return 1;
  }
}
