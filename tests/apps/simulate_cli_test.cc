// End-to-end tests of frictune simulate: exit codes, messages, JSON and CSV outputs.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/run_frictune.h"
#include "scratch_files.h"
#include "test_support.h"

namespace frictune {
namespace {

using testing::TempPath;
using testing::CommandResult;

CommandResult Simulate(const std::string& arguments) {
  return testing::Frictune("simulate " + arguments);
}

TEST(SimulateCli, HelpTeachesWithAnExample) {
  const CommandResult help = Simulate("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("Example"), std::string::npos);
  EXPECT_NE(help.output.find("--controller"), std::string::npos);
}

TEST(SimulateCli, WritesTheContractsJsonKeysAndTheTimeSeries) {
  const std::string json_path = TempPath("run.json"), csv_path = TempPath("run.csv");
  const CommandResult run = Simulate("--config " + testing::SourcePath("data/picking_manipulator.json") +
                                     " --load 1.5 --duration 2 --json " + json_path + " --csv " + csv_path);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("convergence time"), std::string::npos);
  std::ifstream json_file(json_path);
  const nlohmann::json json = nlohmann::json::parse(json_file);
  for (const char* key : {"convergence_time", "iae", "max_abs_current", "chattering"}) {
    EXPECT_TRUE(json["metrics"].contains(key)) << key;
  }
  EXPECT_EQ(json["config"]["plant"]["payload"], 1.5);
  // A 2 s run ends before the steady window (t >= 5 s): no steady error, said so.
  EXPECT_TRUE(json["metrics"]["steady_rms_error"].is_null());
  EXPECT_NE(run.output.find("steady RMS error     none: the run ends before t = 5 s\n"),
            std::string::npos)
      << run.output;
  std::ifstream csv(csv_path);
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t,x_d,x,e,s,current,u_hat,", 0), 0u) << header;
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 2001);  // 2 s at 1 kHz, both ends
}

TEST(SimulateCli, BadValueFailsWithOneLineNamingTheKeyAndLeavesNoFile) {
  const std::string json_path = TempPath("bad.json");
  const CommandResult run = Simulate("--set plant.rotor_inertia=-1 --json " + json_path);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.output,
            "error: --set 'plant.rotor_inertia=-1': plant.rotor_inertia must be >= 0, while -1 "
            "was given\n");
  EXPECT_FALSE(std::filesystem::exists(json_path));
}

TEST(SimulateCli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(Simulate("--controller lqr").exit_code, 2);
  EXPECT_EQ(Simulate("--reference ramp").exit_code, 2);
}

// Every bad command-line value exits 2 and names the option and the value, whether the
// option's own check, the configuration's type check or the simulator's range check finds
// it; a bad file exits 1 naming the file.
TEST(SimulateCli, EveryBadCommandLineValueExitsTwoNamingOptionAndValue) {
  const struct {
    const char* arguments;
    const char* message;
  } cases[] = {
      {"--load heavy", "error: --load 'heavy': plant.payload must be a number, while 'heavy' was given\n"},
      {"--load -1", "error: --load '-1': plant.payload must be >= 0, while -1 was given\n"},
      {"--set plant.payload=nan",
       "error: --set 'plant.payload=nan': plant.payload must be a finite number, while 'nan' was given\n"},
      {"--set plant.mass_of_moon=1",
       "error: --set 'plant.mass_of_moon=1': unknown key 'plant.mass_of_moon' (the keys are "
       "those of data/picking_manipulator.json)\n"},
      {"--set plant.payload", "error: --set 'plant.payload' must have the form KEY=VALUE\n"},
      {"--sample-time 0", "error: --sample-time '0': control.sample_time must be > 0, while 0 was given\n"},
      // Rules that relate two keys blame the one the command line set.
      {"--controller tsm --set tsm.p=5",
       "error: --set 'tsm.p=5': tsm.q must be < tsm.p, while q = 5 and p = 5 were given\n"},
      {"--set anftsm.a2=2",
       "error: --set 'anftsm.a2=2': anftsm.a2 must be in (1, 2), while 2 was given\n"},
  };
  for (const auto& c : cases) {
    const CommandResult run = Simulate(std::string(c.arguments) + " --duration 0.01");
    EXPECT_EQ(run.exit_code, 2) << c.arguments;
    EXPECT_EQ(run.output, c.message) << c.arguments;
  }
  // A sample time too long for the RK4 substeps is the --sample-time the user gave.
  const CommandResult slow = Simulate("--sample-time 5 --duration 10");
  EXPECT_EQ(slow.exit_code, 2) << slow.output;
  EXPECT_EQ(slow.output.rfind("error: --sample-time '5': control.substeps = ", 0), 0u)
      << slow.output;
  // The same value in a configuration file is bad file content: exit 1 naming the file.
  const std::string config = TempPath("bad_config.json");
  std::ofstream(config) << R"({"control": {"sample_time": 0}})";
  const CommandResult in_file = Simulate("--config " + config + " --duration 0.01");
  EXPECT_EQ(in_file.exit_code, 1);
  EXPECT_EQ(in_file.output,
            "error: " + config + ": control.sample_time must be > 0, while 0 was given\n");
  // A slip of a preset's name is named with the preset, not only as a missing file.
  const CommandResult slip = Simulate("--friction paper-tabel2 --duration 0.01");
  EXPECT_EQ(slip.exit_code, 1);
  EXPECT_EQ(slip.output,
            "error: paper-tabel2: cannot open file (did you mean paper-table2? a fit JSON, or "
            "paper-table2, none or off)\n");
  const std::string bad_fit = TempPath("bad_fit.json");
  std::ofstream(bad_fit) << "{\"params\": 3}";
  const CommandResult file = Simulate("--friction " + bad_fit + " --duration 0.01");
  EXPECT_EQ(file.exit_code, 1) << file.output;
  EXPECT_NE(file.output.find(bad_fit), std::string::npos) << file.output;
}

TEST(SimulateCli, FlagsThatDoNotApplyWarn) {
  const CommandResult seed = Simulate("--duration 0.01 --seed 3");
  ASSERT_EQ(seed.exit_code, 0) << seed.output;
  EXPECT_NE(seed.output.find("warning: --seed changes only runs with noise"), std::string::npos)
      << seed.output;
  const CommandResult noisy = Simulate("--duration 0.01 --seed 3 --sensor encoder");
  ASSERT_EQ(noisy.exit_code, 0) << noisy.output;
  EXPECT_EQ(noisy.output.find("warning"), std::string::npos) << noisy.output;
  const CommandResult pid = Simulate("--duration 0.01 --controller pid --switching sgn");
  ASSERT_EQ(pid.exit_code, 0) << pid.output;
  EXPECT_NE(pid.output.find("warning: --switching applies to the sliding-mode controllers"),
            std::string::npos)
      << pid.output;
}

// --set friction.compensation=on means what --compensation on means: the plant's model.
TEST(SimulateCli, CompensationOnIsTheSameThroughTheFlagAndSet) {
  const CommandResult flag = Simulate("--duration 0.5 --compensation on");
  const CommandResult set = Simulate("--duration 0.5 --set friction.compensation=on");
  const CommandResult model = Simulate("--duration 0.5 --set friction.compensation=model");
  const CommandResult off = Simulate("--duration 0.5 --compensation off");
  ASSERT_EQ(flag.exit_code, 0) << flag.output;
  ASSERT_EQ(set.exit_code, 0) << set.output;
  EXPECT_EQ(flag.output, set.output);
  EXPECT_EQ(flag.output, model.output);
  EXPECT_NE(flag.output, off.output);  // compensation changes the run, so the test can fail
}

// --unmodelled gives the plant a ripple that the compensation leaves out, as the key
// does; the run says so and changes; a bad effect is an error naming the key.
TEST(SimulateCli, UnmodelledEffectsReachThePlantAndAreNamed) {
  const std::string ripple = "position-ripple:harmonics=1,ripple_period=0.02,ripple_a1=1";
  const CommandResult flag = Simulate("--duration 0.5 --unmodelled " + ripple);
  const CommandResult set = Simulate("--duration 0.5 --set friction.unmodelled_effects=" + ripple);
  const CommandResult plain = Simulate("--duration 0.5");
  ASSERT_EQ(flag.exit_code, 0) << flag.output;
  EXPECT_EQ(flag.output, set.output);
  EXPECT_NE(flag.output.find("plant friction paper-table2 with the unmodelled effects '" + ripple +
                             "', compensation model\n"),
            std::string::npos)
      << flag.output;
  EXPECT_EQ(plain.output.find("unmodelled"), std::string::npos);
  EXPECT_NE(flag.output.substr(flag.output.find("  convergence")),
            plain.output.substr(plain.output.find("  convergence")));
  const CommandResult bad = Simulate("--duration 0.5 --unmodelled ripple");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.output.rfind("error: --unmodelled 'ripple': friction.unmodelled_effects 'ripple': "
                             "unknown effect 'ripple'", 0),
            0u)
      << bad.output;
}

// A loop unstable enough to leave the finite numbers stops with exit 1 and says when.
TEST(SimulateCli, ADivergedRunExitsOneSayingWhen) {
  const std::string json_path = TempPath("diverged.json");
  const CommandResult run =
      Simulate("--controller pid --set pid.kp=1e308 --current-limit 1e308 --json " + json_path);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.output.rfind("error: diverged at t = ", 0), 0u) << run.output;
  EXPECT_NE(run.output.find(" s: the motor torque is not finite"), std::string::npos) << run.output;
  EXPECT_FALSE(std::filesystem::exists(json_path));
}

// A run whose samples would not fit in memory (1e12 samples of 1 ms: about 10^14 bytes,
// more than any machine this runs on) is refused before it starts, saying why: a usage
// error of the --duration given.
TEST(SimulateCli, ARunTooLongForMemoryIsRefusedBeforeItStarts) {
  const CommandResult run = Simulate("--duration 1e9");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.output.rfind("error: --duration '1e9': scenario.duration = ", 0), 0u) << run.output;
  EXPECT_NE(run.output.find("would take over half this machine's memory"), std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("shorten the run or lengthen the sample time"), std::string::npos);
}

TEST(SimulateCli, SeedChangesOnlyNoisyRuns) {
  const std::string a = TempPath("a.json"), b = TempPath("b.json");
  ASSERT_EQ(Simulate("--disturbance noise --duration 1 --seed 1 --json " + a).exit_code, 0);
  ASSERT_EQ(Simulate("--disturbance noise --duration 1 --seed 2 --json " + b).exit_code, 0);
  std::ifstream fa(a), fb(b);
  const nlohmann::json ja = nlohmann::json::parse(fa), jb = nlohmann::json::parse(fb);
  EXPECT_NE(ja["metrics"]["iae"], jb["metrics"]["iae"]);
}

}  // namespace
}  // namespace frictune
