// End-to-end tests of the frictune command: exit codes, messages and output files.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/run_frictune.h"
#include "scratch_files.h"
#include "test_support.h"

namespace frictune {
namespace {

using testing::CommandResult;
using testing::Frictune;

class Cli : public ::testing::Test {
 protected:
  std::string Path(const std::string& name) const { return testing::TempPath(name); }
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(Path(name)) << text;
    return Path(name);
  }
};

TEST_F(Cli, GenerateThenIdentifyRecoversTheParametersAndWritesJson) {
  const CommandResult generate = Frictune("generate --preset paper-table2 --noise 0 --speeds log:0.02:5:40 -o " +
                                Path("sweep.csv"));
  ASSERT_EQ(generate.exit_code, 0) << generate.output;
  const CommandResult identify = Frictune("identify " + Path("sweep.csv") +
                                " --generations 3000 --seed 2 --json " + Path("fit.json"));
  ASSERT_EQ(identify.exit_code, 0) << identify.output;
  EXPECT_NE(identify.output.find("Fc_pos"), std::string::npos);
  EXPECT_NE(identify.output.find("RMS residual"), std::string::npos);
  std::ifstream file(Path("fit.json"));
  const nlohmann::json json = nlohmann::json::parse(file);
  for (const char* key : {"method", "params", "cost", "rms", "evaluations", "seconds"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json.at("method"), "ga");
  EXPECT_LE(json.at("evaluations").get<long>(), 300L * 3000L);
  EXPECT_GT(json.at("evaluations").get<long>(), 300L * 3000L / 2);
  EXPECT_NEAR(json.at("params").at("vs_neg").get<double>(), 1.2681, 0.02 * 1.2681);
  EXPECT_LT(json.at("rms").get<double>(), 1e-2);
}

// Without noise the seed changes nothing: it is warned about and not recorded.
TEST_F(Cli, GenerateWarnsAboutOptionsThatChangeNothing) {
  const CommandResult run =
      Frictune("generate --speeds 1,2 --seed 5 --gear-ratio 100 -o " + Path("t.csv") + " --json " +
               Path("t.json"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("warning: --seed changes only noisy sweeps"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("warning: --gear-ratio applies to --column current"), std::string::npos)
      << run.output;
  std::ifstream json_file(Path("t.json"));
  EXPECT_FALSE(nlohmann::json::parse(json_file).contains("seed"));
  std::ifstream csv(Path("t.csv"));
  std::stringstream text;
  text << csv.rdbuf();
  EXPECT_EQ(text.str().find("seed"), std::string::npos) << text.str();
  const CommandResult noisy = Frictune("generate --speeds 1,2 --noise 0.1 --seed 5 -o " + Path("n.csv"));
  ASSERT_EQ(noisy.exit_code, 0) << noisy.output;
  EXPECT_EQ(noisy.output.find("warning"), std::string::npos) << noisy.output;
}

TEST_F(Cli, GenerateWritesCurrentThroughTheDrive) {
  const CommandResult run = Frictune("generate --speeds 1,2 --column current -o " + Path("c.csv"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream file(Path("c.csv"));
  std::stringstream text;
  text << file.rdbuf();
  EXPECT_NE(text.str().find("speed,current\n"), std::string::npos);
}

TEST_F(Cli, BadDataExitsOneWithFileLineAndColumn) {
  const std::string csv = Write("run3.csv", "speed,torque\n1,2\n2,abc\n");
  const CommandResult run = Frictune("identify " + csv);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.output, "error: " + csv + ":3:2: 'abc' is not a number\n");
}

TEST_F(Cli, MissingFileExitsOne) {
  const CommandResult run = Frictune("identify " + Path("absent.csv"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("cannot open file"), std::string::npos);
}

// A file to write in a folder that does not exist is a usage error found before any
// fit runs, not a "cannot write" after it.
TEST_F(Cli, AnOutputInAMissingFolderExitsTwoBeforeTheRun) {
  const std::string data = Write("sweep.csv", "speed,torque\n1,2\n2,3\n-1,-2\n-2,-3\n");
  for (const std::string& command :
       {"identify " + data + " --json /no/such/folder/fit.json",
        "identify " + data + " --report /no/such/folder/fit.html",
        std::string("generate -o /no/such/folder/sweep.csv")}) {
    const CommandResult run = Frictune(command);
    EXPECT_EQ(run.exit_code, 2) << command;
    EXPECT_NE(run.output.find("its folder /no/such/folder does not exist"), std::string::npos)
        << command << ": " << run.output;
  }
}

// A method that cannot run with the options given is a usage error, and nothing is said
// beside it: no warning that an option it needs would be ignored, no warning about an
// option for a method that is not a method.
TEST_F(Cli, AMethodThatCannotRunExitsTwoWithItsErrorAlone) {
  const std::string data = testing::Table2SweepPath();
  for (const auto& [command, error] : std::vector<std::pair<std::string, std::string>>{
           {"identify " + data + " --method separable --loss huber",
            "error: --method: method 'separable' minimises plain least squares J_e; the huber "
            "loss needs a ceres stage (e.g. separable+ceres)\n"},
           {"compare " + data + " --methods sep --generations 50", "error: --methods: "},
           {"identify " + data + " --method separable --add lugre",
            "error: --method: separable does not apply to the lugre model"},
           {"identify " + data + " --add quadratic-viscous,quadratic-viscous",
            "error: --add: "}}) {
    const CommandResult run = Frictune(command);
    EXPECT_EQ(run.exit_code, 2) << command;
    EXPECT_EQ(run.output.rfind(error, 0), 0u) << command << ": " << run.output;
    EXPECT_EQ(run.output.find("warning"), std::string::npos) << command << ": " << run.output;
  }
}

// A directory given where a file belongs, as data or as a fit, is named as such.
TEST_F(Cli, ADirectoryForAFileExitsOneNamingIt) {
  const std::string folder = std::filesystem::temp_directory_path().string();
  for (const std::string& command :
       {"identify " + folder, "diagnose " + folder, "simulate --friction " + folder}) {
    const CommandResult run = Frictune(command);
    EXPECT_EQ(run.exit_code, 1) << command;
    EXPECT_NE(run.output.find(": is a directory, not a file"), std::string::npos)
        << command << ": " << run.output;
  }
}

TEST_F(Cli, OneDirectionOnlyWarnsAndReportsTheOtherBranchUnidentified) {
  std::string text = "speed,torque\n";
  for (double v : {0.1, 0.3, 0.6, 1.0, 2.0, 4.0}) text += std::to_string(v) + "," + std::to_string(1.0 + 0.2 * v) + "\n";
  const CommandResult run = Frictune("identify " + Write("forward.csv", text) + " --generations 200 --json " +
                           Path("f.json"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("warning: "), std::string::npos);
  EXPECT_NE(run.output.find("(no data)"), std::string::npos);
  std::ifstream file(Path("f.json"));
  const nlohmann::json json = nlohmann::json::parse(file);
  EXPECT_TRUE(json.at("params").at("Fc_neg").is_null());
  EXPECT_TRUE(json.at("params").at("Fc_pos").is_number());
}

TEST_F(Cli, PaperPresetRunsOnePopulationAndLaterOptionsOverrideIt) {
  const std::string data = testing::Table2SweepPath();
  const CommandResult paper = Frictune("identify " + data + " --preset paper --generations 100");
  ASSERT_EQ(paper.exit_code, 0) << paper.output;
  EXPECT_NE(paper.output.find("population 300 in 1 island, generations 100"), std::string::npos)
      << paper.output;
  const CommandResult islands =
      Frictune("identify " + data + " --islands 3 --preset paper --generations 100");
  ASSERT_EQ(islands.exit_code, 0) << islands.output;
  EXPECT_NE(islands.output.find("in 3 islands"), std::string::npos) << islands.output;
  const CommandResult bad = Frictune("identify " + data + " --preset fast");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("fast"), std::string::npos) << bad.output;
}

TEST_F(Cli, ZeroSpeedRowsAreDroppedWithAWarning) {
  const CommandResult run = Frictune("identify " + Write("z.csv", "speed,torque\n0,1\n1,1\n2,1.1\n3,1.2\n4,1.3\n") +
                           " --generations 50");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("dropped 1 row(s) with zero speed"), std::string::npos);
}

TEST_F(Cli, TooFewRowsExitsOne) {
  const CommandResult run = Frictune("identify " + Write("few.csv", "speed,torque\n1,1\n2,1.1\n"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("too few for the 4 parameters"), std::string::npos);
}

TEST_F(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(Frictune("").exit_code, 2);
  EXPECT_EQ(Frictune("identify").exit_code, 2);
  EXPECT_EQ(Frictune("identify x.csv --population 1").exit_code, 2);
  EXPECT_EQ(Frictune("identify x.csv --frobnicate").exit_code, 2);
  EXPECT_EQ(Frictune("nonsense").exit_code, 2);
}

TEST_F(Cli, BadBoundExitsTwoNamingOptionAndValue) {
  const CommandResult range = Frictune("identify " + testing::Table2SweepPath() + " --bound vs_pos=0:1");
  EXPECT_EQ(range.exit_code, 2);
  EXPECT_EQ(range.output,
            "error: --bound 'vs_pos=0:1': lower bound of vs_pos must be > 0 (Stribeck speed, "
            "positive branch, searched on a log scale), while 0 was given\n");
  const CommandResult syntax = Frictune("identify " + testing::Table2SweepPath() + " --bound vs_pos=a:1");
  EXPECT_EQ(syntax.exit_code, 2);
  EXPECT_EQ(syntax.output, "error: --bound: bound 'vs_pos=a:1': 'a' is not a finite number\n");
  const CommandResult name = Frictune("identify " + testing::Table2SweepPath() + " --bound vs=0.1:1");
  EXPECT_EQ(name.exit_code, 2);
  EXPECT_NE(name.output.find("unknown parameter 'vs' (this model has Fc_pos,"), std::string::npos)
      << name.output;
  const CommandResult slip = Frictune("identify " + testing::Table2SweepPath() + " --bound sigma=0:1");
  EXPECT_NE(slip.output.find("unknown parameter 'sigma' (did you mean sigma_pos or sigma_neg? this "
                             "model has Fc_pos,"),
            std::string::npos)
      << slip.output;
}

// Values checked by the library's own rules are still found while parsing: exit 2 naming
// the option, before any file is read.
TEST_F(Cli, BadDriveAndSpeedValuesExitTwoNamingTheOption) {
  const CommandResult efficiency = Frictune("identify absent.csv --efficiency 1.5");
  EXPECT_EQ(efficiency.exit_code, 2);
  EXPECT_NE(efficiency.output.find("--efficiency: drive.efficiency (eta1) must be in (0, 1], "
                                   "while 1.5 was given"),
            std::string::npos)
      << efficiency.output;
  // Zero is out by the same rule, and a value just above 1 is shown as typed.
  for (const char* value : {"0", "1.0000001"}) {
    const CommandResult edge = Frictune(std::string("identify absent.csv --efficiency ") + value);
    EXPECT_EQ(edge.exit_code, 2);
    EXPECT_NE(edge.output.find(std::string("must be in (0, 1], while ") + value + " was given"),
              std::string::npos)
        << edge.output;
  }
  const CommandResult ratio = Frictune("compare absent.csv --gear-ratio abc");
  EXPECT_EQ(ratio.exit_code, 2);
  EXPECT_NE(ratio.output.find("--gear-ratio: 'abc' is not a finite number"), std::string::npos)
      << ratio.output;
  const CommandResult speeds = Frictune("generate --speeds log:1 -o " + Path("x.csv"));
  EXPECT_EQ(speeds.exit_code, 2);
  EXPECT_NE(speeds.output.find("--speeds: speeds 'log:1' must be of the form log:MIN:MAX:N"),
            std::string::npos)
      << speeds.output;
  EXPECT_FALSE(std::filesystem::exists(Path("x.csv")));
}

// A command line refused while parsing: exit 2, and "error: " `message` as the first line.
struct UsageError {
  std::string arguments, message;
};

void ExpectUsageError(const UsageError& error) {
  const CommandResult run = Frictune(error.arguments);
  EXPECT_EQ(run.exit_code, 2) << error.arguments;
  EXPECT_EQ(run.output.substr(0, run.output.find('\n')), "error: " + error.message)
      << error.arguments;
}

// A number option with a sign rule states the rule and the value given, and takes no
// "nan" or "inf"; --help still shows the rule in the option's type.
TEST_F(Cli, SignRulesExitTwoStatingTheRuleAndTheValue) {
  const std::string output = " -o " + Path("x.csv");
  const UsageError cases[] = {
      {"generate --sample-time 0" + output,
       "--sample-time: must be a finite number > 0, while '0' was given"},
      {"generate --noise -0.1" + output,
       "--noise: must be a finite number >= 0, while '-0.1' was given"},
      {"generate --noise nan" + output,
       "--noise: must be a finite number >= 0, while 'nan' was given"},
      {"generate --motion sinusoid --duration inf" + output,
       "--duration: must be a finite number > 0, while 'inf' was given"},
      {"identify absent.csv --xtol -1",
       "--xtol: must be a finite number >= 0, while '-1' was given"},
      {"identify absent.csv --crossover nan",
       "--crossover: must be a finite number from 0 to 1, while 'nan' was given"},
      {"identify absent.csv --mutation-end 1.5",
       "--mutation-end: must be a finite number from 0 to 1, while '1.5' was given"},
      {"identify absent.csv --loss-scale abc",
       "--loss-scale: must be a finite number >= 0, while 'abc' was given"},
  };
  for (const UsageError& c : cases) ExpectUsageError(c);
  EXPECT_FALSE(std::filesystem::exists(Path("x.csv")));
  // The bounds themselves are allowed.
  EXPECT_EQ(Frictune("generate --noise 0 --sample-time 1e-4 -o " + Path("zero_noise.csv")).exit_code, 0);
  const CommandResult help = Frictune("generate --help");
  EXPECT_NE(help.output.find("--noise FLOAT:NONNEGATIVE"), std::string::npos) << help.output;
  EXPECT_NE(help.output.find("--sample-time FLOAT:POSITIVE"), std::string::npos) << help.output;
}

// An integer option states its range and the value given, where CLI11 alone would wrap a
// seed of -3 round to 2^64 - 3, saturate one beyond 2^64, call 2.5 "not in range 2 to
// 1000000" or say only "Could not convert".
TEST_F(Cli, WholeNumberRulesExitTwoStatingTheRangeAndTheValue) {
  const std::string sweep = "identify " + testing::Table2SweepPath();
  const UsageError cases[] = {
      {sweep + " --seed -3",
       "--seed: must be a whole number from 0 to 18446744073709551615, while '-3' was given"},
      {sweep + " --seed 18446744073709551616",
       "--seed: must be a whole number from 0 to 18446744073709551615, while "
       "'18446744073709551616' was given"},
      {sweep + " --population 2.5",
       "--population: must be a whole number from 2 to 1000000, while '2.5' was given"},
      {sweep + " --generations 1e3",
       "--generations: must be a whole number from 1 to 100000000, while '1e3' was given"},
      {sweep + " --threads 2147483648",
       "--threads: must be a whole number from 0 to 2147483647, while '2147483648' was given"},
      {"diagnose " + testing::Table2SweepPath() + " --folds 1",
       "--folds: must be a whole number from 2 to 50, while '1' was given"},
      {"generate --repeats 0 -o " + Path("x.csv"),
       "--repeats: must be a whole number from 1 to 2147483647, while '0' was given"},
      {"tune --controller pid --budget 2.5",
       "--budget: must be a whole number from 10 to 9223372036854775807, while '2.5' was given"},
      {"merge " + Path("absent") + " --list -1",
       "--list: must be a whole number from 0 to 18446744073709551615, while '-1' was given"},
  };
  for (const UsageError& c : cases) ExpectUsageError(c);
  EXPECT_FALSE(std::filesystem::exists(Path("x.csv")));
  // The ends of a range are taken, the largest seed included, and the seed is the one given.
  const CommandResult largest =
      Frictune(sweep + " --seed 18446744073709551615 --population 2 --islands 1 --generations 1");
  EXPECT_EQ(largest.exit_code, 0) << largest.output;
  EXPECT_NE(largest.output.find("seed 18446744073709551615)"), std::string::npos) << largest.output;
  const CommandResult help = Frictune("identify --help");
  EXPECT_NE(help.output.find("--population INT:in [2, 1000000]"), std::string::npos) << help.output;
  EXPECT_NE(help.output.find("--threads INT:NONNEGATIVE"), std::string::npos) << help.output;
  EXPECT_NE(help.output.find("--seed UINT=1 "), std::string::npos) << help.output;
}

// A misspelt option or command is named with the nearest ones, where CLI11 alone says
// "The following arguments were not expected: ga --methd" (in reverse order) or, for a
// misspelt command, "A subcommand is required"; an effects option of another command
// names this command's own. The second line says which --help to run.
TEST_F(Cli, UnknownOptionsAndCommandsAreNamedWithTheNearestOnes) {
  const std::string sweep = " " + testing::Table2SweepPath();
  const std::string output = " -o " + Path("x.csv");
  const UsageError cases[] = {
      {"identify" + sweep + " --methd ga",
       "frictune identify has no option --methd; did you mean --method?"},
      {"identify" + sweep + " --jsn=fit.json",
       "frictune identify has no option --jsn; did you mean --json?"},
      {"identify" + sweep + " --flip",
       "frictune identify has no option --flip; did you mean --flip-sign?"},
      {"compare" + sweep + " --method ga",
       "frictune compare has no option --method; did you mean --methods?"},
      {"diagnose" + sweep + " --add load-dependent",
       "frictune diagnose has no option --add; it takes effects with --model"},
      {"identify" + sweep + " --model +quadratic-viscous",
       "frictune identify has no option --model; it takes effects with --add"},
      {"generate --add quadratic-viscous" + output,
       "frictune generate has no option --add; it takes effects with --effect"},
      {"simulate --folds 3",
       "frictune simulate has no option --folds (--folds is an option of diagnose and batch)"},
      {"identify" + sweep + " --version",
       "frictune identify has no option --version (--version goes before the command: "
       "frictune --version)"},
      {"identify" + sweep + " -z", "frictune identify has no option -z"},
      {"identify" + sweep + " second.csv",
       "unexpected argument 'second.csv': frictune identify takes DATA.csv and options"},
      {"tune anftsm", "unexpected argument 'anftsm': frictune tune takes options only"},
      {"identfy" + sweep, "'identfy' is not a frictune command; did you mean identify?"},
      {"frob", "'frob' is not a frictune command; the commands are identify, compare, diagnose, "
               "generate, effects, tune, simulate, report, batch and merge"},
      {"", "no command given; the commands are identify, compare, diagnose, generate, effects, "
           "tune, simulate, report, batch and merge"},
  };
  for (const UsageError& c : cases) ExpectUsageError(c);
  EXPECT_FALSE(std::filesystem::exists(Path("x.csv")));
  const CommandResult option = Frictune("diagnose" + sweep + " --folds 1");
  EXPECT_EQ(option.output,
            "error: --folds: must be a whole number from 2 to 50, while '1' was given\n"
            "Run 'frictune diagnose --help' for its options.\n");
  const CommandResult command = Frictune("dignose" + sweep);
  EXPECT_EQ(command.output,
            "error: 'dignose' is not a frictune command; did you mean diagnose?\n"
            "Run 'frictune --help' for the commands.\n");
}

// An option given without its value, or a single-valued one given twice, says so in
// words, where CLI11 says "--method: 1 required TEXT missing" and "--json: At Most 1
// required but received 2".
TEST_F(Cli, AMissingOrRepeatedValueIsSaidInWords) {
  const std::string sweep = "identify " + testing::Table2SweepPath();
  const UsageError cases[] = {
      {sweep + " --method", "--method needs a value (TEXT)"},
      {"diagnose " + testing::Table2SweepPath() + " --folds", "--folds needs a value (INT:in [2, 50])"},
      {sweep + " --json a.json --json b.json", "--json takes one value, while 2 were given"},
  };
  for (const UsageError& c : cases) ExpectUsageError(c);
}

// An option that takes one of a few words lists them and names the nearest to a slip,
// where CLI::IsMember says "anftms not in {anftsm,smc,tsm,ntsm,pid}"; --help shows the
// words as before.
TEST_F(Cli, AWordOptionListsItsWordsAndTheNearestOne) {
  const UsageError cases[] = {
      {"simulate --controller anftms",
       "--controller: must be one of anftsm, smc, tsm, ntsm, pid, while 'anftms' was given; "
       "did you mean anftsm?"},
      {"tune --controller lqr",
       "--controller: must be one of anftsm, smc, tsm, ntsm, pid, while 'lqr' was given"},
      {"identify " + testing::Table2SweepPath() + " --preset papr",
       "--preset: must be one of frictune, paper, while 'papr' was given; did you mean paper?"},
  };
  for (const UsageError& c : cases) ExpectUsageError(c);
  const CommandResult help = Frictune("tune --help");
  EXPECT_NE(help.output.find("--controller TEXT:{anftsm,smc,tsm,ntsm,pid}"), std::string::npos)
      << help.output;
}

// The default of 4 islands is one the user never chose: the message says so and what to
// change.
TEST_F(Cli, APopulationTooSmallForItsIslandsSaysWhatToChange) {
  const CommandResult run = Frictune("identify " + testing::Table2SweepPath() + " --population 7");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("--population 7 is split over 4 islands (--islands, the default), 1 "
                            "per island, and the GA needs at least 2 per island: raise "
                            "--population to 8 or more, or lower --islands"),
            std::string::npos)
      << run.output;
  // The advice holds: 8 runs, and so does 7 on fewer islands.
  EXPECT_EQ(Frictune("identify " + testing::Table2SweepPath() +
                     " --population 8 --generations 5 --quiet").exit_code, 0);
  EXPECT_EQ(Frictune("identify " + testing::Table2SweepPath() +
                     " --population 7 --islands 3 --generations 5 --quiet").exit_code, 0);
  // A method without a GA stage does not care.
  EXPECT_EQ(Frictune("identify " + testing::Table2SweepPath() +
                     " --method separable --population 7").exit_code, 0);
}

TEST_F(Cli, OptionsForAnotherMethodWarnAndADeterministicMethodPrintsNoSeed) {
  const CommandResult run = Frictune("identify " + testing::Table2SweepPath() +
                                     " --method separable --generations 50 --max-iterations 9 "
                                     "--seed 4 --json " + Path("s.json"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("warning: --generations applies to ga stages, and 'separable' has "
                            "none: ignored"),
            std::string::npos) << run.output;
  EXPECT_NE(run.output.find("warning: --max-iterations applies to ceres stages"),
            std::string::npos) << run.output;
  EXPECT_NE(run.output.find("warning: --seed does not change 'separable' (deterministic)"),
            std::string::npos) << run.output;
  EXPECT_NE(run.output.find("method: separable\n"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("seed 4"), std::string::npos) << run.output;
  std::ifstream file(Path("s.json"));
  EXPECT_FALSE(nlohmann::json::parse(file).contains("seed"));

  // The GA uses what it is given, so it warns about nothing and prints its seed.
  const CommandResult ga = Frictune("identify " + testing::Table2SweepPath() +
                                    " --generations 20 --seed 4 --quiet");
  ASSERT_EQ(ga.exit_code, 0) << ga.output;
  EXPECT_EQ(ga.output.find("warning"), std::string::npos) << ga.output;
  EXPECT_NE(ga.output.find("seed 4)"), std::string::npos) << ga.output;
}

// A ragged row names the fields it has and the header's; a missing column lists those
// present; a semicolon-separated file with a comma header says what it looks like.
TEST_F(Cli, BadFileContentExitsOneWithFileLineAndColumn) {
  const std::string ragged = Write("ragged.csv", "speed,torque\n1,2\n3,4,5\n");
  const CommandResult row = Frictune("identify " + ragged);
  EXPECT_EQ(row.exit_code, 1);
  EXPECT_EQ(row.output, "error: " + ragged + ":3:3: row has 3 fields, the header has 2\n");
  const std::string missing = Write("missing.csv", "velocity,torque\n1,2\n");
  const CommandResult column = Frictune("identify " + missing);
  EXPECT_EQ(column.exit_code, 1);
  EXPECT_EQ(column.output, "error: " + missing +
                               ":1: missing required column 'speed' (the header has: velocity, "
                               "torque)\n");
}

TEST_F(Cli, OppositeSignConventionIsRefusedWithAHintAndReadWithFlipSign) {
  std::string text = "speed,torque\n";
  for (double v : {-3.0, -2.0, -1.5, -1.0, -0.7, -0.4, -0.2, -0.1, 0.1, 0.2, 0.4, 0.7, 1.0, 1.5, 2.0, 3.0}) {
    text += std::to_string(v) + "," + std::to_string(v > 0 ? -(1.0 + 0.2 * v) : 1.0 - 0.2 * v) + "\n";
  }
  const std::string csv = Write("flipped.csv", text);
  const CommandResult refused = Frictune("identify " + csv + " --method separable");
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.output.find("--flip-sign"), std::string::npos) << refused.output;
  const CommandResult flipped =
      Frictune("identify " + csv + " --method separable --flip-sign --json " + Path("f.json"));
  ASSERT_EQ(flipped.exit_code, 0) << flipped.output;
  std::ifstream file(Path("f.json"));
  const nlohmann::json json = nlohmann::json::parse(file);
  // Flipped, the data are 1 + 0.2 |v| per branch: the viscous slope is recovered exactly.
  EXPECT_NEAR(json.at("params").at("sigma_pos").get<double>(), 0.2, 1e-6);
  EXPECT_NEAR(json.at("params").at("sigma_neg").get<double>(), 0.2, 1e-6);
}

TEST_F(Cli, HelpTeachesAndExitsZero) {
  const CommandResult run = Frictune("identify --help");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.output.find("--population"), std::string::npos);
  EXPECT_NE(run.output.find("Example"), std::string::npos);
}

TEST_F(Cli, IdentifyWithEachMethodPrintsUncertaintyAndTheSolverSummary) {
  const CommandResult separable = Frictune("identify " + testing::Table2SweepPath() +
                                           " --method separable --json " + Path("s.json"));
  ASSERT_EQ(separable.exit_code, 0) << separable.output;
  EXPECT_NE(separable.output.find("95 % interval"), std::string::npos);
  EXPECT_NE(separable.output.find("0.0181876"), std::string::npos);  // the optimum J_e
  std::ifstream file(Path("s.json"));
  const nlohmann::json json = nlohmann::json::parse(file);
  EXPECT_EQ(json.at("method"), "separable");
  EXPECT_TRUE(json.at("uncertainty").at("parameters").at("vs_pos").at("well_identified").get<bool>());

  const CommandResult ceres = Frictune("identify " + testing::Table2SweepPath() +
                                       " --method ga+ceres --generations 300 --threads 1");
  ASSERT_EQ(ceres.exit_code, 0) << ceres.output;
  EXPECT_NE(ceres.output.find("stage ceres: CONVERGENCE"), std::string::npos) << ceres.output;
  const CommandResult nlopt = Frictune("identify " + testing::Table2SweepPath() +
                                       " --method nlopt:LD_LBFGS");
  ASSERT_EQ(nlopt.exit_code, 0) << nlopt.output;
  EXPECT_NE(nlopt.output.find("0.0181876"), std::string::npos) << nlopt.output;
}

// sigma_pos fits 0.9523 with the 95 % interval [0.9452, 0.9594] on this sweep: a box whose
// upper bound 0.955 lies inside that interval, but not at the value, keeps the interval
// and says in the table and the JSON that it reaches past the box.
TEST_F(Cli, AnIntervalReachingPastTheBoxIsNotedInTheTableAndTheJson) {
  const CommandResult run = Frictune("identify " + testing::Table2SweepPath() +
                                     " --method separable --quiet --bound sigma_pos=0:0.955"
                                     " --json " + Path("s.json"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("(note below)"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("note: sigma_pos: its 95 % interval reaches past the search box's "
                            "upper bound 0.955"),
            std::string::npos)
      << run.output;
  std::ifstream file(Path("s.json"));
  const nlohmann::json parameters = nlohmann::json::parse(file).at("uncertainty").at("parameters");
  EXPECT_TRUE(parameters.at("sigma_pos").at("well_identified").get<bool>());
  EXPECT_GT(parameters.at("sigma_pos").at("ci95").at(1).get<double>(), 0.955);
  EXPECT_NE(parameters.at("sigma_pos").at("note").get<std::string>().find("upper bound 0.955"),
            std::string::npos);
  EXPECT_FALSE(parameters.at("sigma_neg").contains("note"));
}

TEST_F(Cli, BadMethodsAreUsageErrorsNamingTheProblem) {
  const CommandResult unknown = Frictune("identify " + testing::Table2SweepPath() + " --method simplex");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("unknown method 'simplex'"), std::string::npos) << unknown.output;
  const CommandResult algorithm = Frictune("compare " + testing::Table2SweepPath() +
                                           " --methods separable,nlopt:LN_NOPE");
  EXPECT_EQ(algorithm.exit_code, 2);
  EXPECT_NE(algorithm.output.find("LN_NOPE"), std::string::npos) << algorithm.output;
  const CommandResult loss = Frictune("identify " + testing::Table2SweepPath() +
                                      " --method separable --loss huber");
  EXPECT_EQ(loss.exit_code, 2);
  EXPECT_NE(loss.output.find("needs a ceres stage"), std::string::npos) << loss.output;
}

TEST_F(Cli, CompareTabulatesEveryMethodAndWritesFits) {
  const CommandResult run = Frictune("compare " + testing::Table2SweepPath() +
                                     " --generations 300 --threads 1 --seed 4 --json " +
                                     Path("c.json"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* method : {"ga", "ga+ceres", "ceres", "nlopt:LN_BOBYQA", "separable"}) {
    EXPECT_NE(run.output.find(method), std::string::npos) << method;
  }
  EXPECT_NE(run.output.find("J_e above best"), std::string::npos);
  std::ifstream file(Path("c.json"));
  const nlohmann::json json = nlohmann::json::parse(file);
  ASSERT_EQ(json.at("fits").size(), 5u);
  const double best = json.at("fits").at(4).at("cost").get<double>();  // separable
  EXPECT_NEAR(best, 0.018188, 5e-7);
  for (const auto& fit : json.at("fits")) {
    for (const char* key : {"method", "params", "cost", "rms", "evaluations", "seconds"}) {
      EXPECT_TRUE(fit.contains(key)) << key;
    }
    EXPECT_GE(fit.at("cost").get<double>(), best * (1.0 - 1e-9)) << fit.at("method");
  }
  // M T at most: the GA does not re-evaluate a child left identical to its parent.
  EXPECT_LE(json.at("fits").at(0).at("evaluations").get<long>(), 300L * 300L);
  EXPECT_GT(json.at("fits").at(0).at("evaluations").get<long>(), 300L * 300L / 2);
}

TEST_F(Cli, CompareRunsOnEveryMeasuredSweep) {
  for (const char* drive : {"drive1", "drive2", "drive3"}) {
    const CommandResult run = Frictune(
        "compare " + testing::SourcePath(std::string("data/measured/rvimlab_tro2021_") + drive +
                                         "_steady_state.csv") +
        " --methods separable,ceres,nlopt:LN_SBPLX,ga+ceres --generations 200 --threads 1");
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(run.output.find("best"), std::string::npos);
    EXPECT_NE(run.output.find("sigma_neg [N*m*s/rad]"), std::string::npos);
  }
}

// Every command's --help shows an example of that command, and `frictune --help`
// sums each command up in one line.
TEST_F(Cli, EveryCommandsHelpTeachesWithAnExample) {
  const CommandResult overview = Frictune("--help");
  EXPECT_EQ(overview.exit_code, 0);
  for (const std::string command : {"identify", "compare", "generate", "simulate", "batch",
                                    "merge", "diagnose", "effects", "tune", "report"}) {
    SCOPED_TRACE(command);
    const CommandResult run = Frictune(command + " --help");
    EXPECT_EQ(run.exit_code, 0);
    const std::size_t example = run.output.find("Example");
    ASSERT_NE(example, std::string::npos);
    EXPECT_NE(run.output.find("frictune " + command + " ", example), std::string::npos);
    const std::size_t line = overview.output.find("\n  " + command + " ");
    ASSERT_NE(line, std::string::npos);
    const std::size_t next = overview.output.find('\n', line + 1);
    // CLI11 indents a summary's continuation lines under the summary.
    EXPECT_NE(overview.output.compare(next + 1, 3, "   "), 0)
        << "the summary of " << command << " runs over one line";
  }
}

TEST_F(Cli, JsonIsNotWrittenWhenTheRunFails) {
  const CommandResult run = Frictune("identify " + Write("bad.csv", "speed\n1\n") + " --json " + Path("out.json"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_FALSE(std::filesystem::exists(Path("out.json")));
}

}  // namespace
}  // namespace frictune
