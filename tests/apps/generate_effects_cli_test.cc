// End-to-end tests of effects on the command line: frictune effects, generate --effect,
// identify --add and the fit file read back by generate and simulate.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/run_frictune.h"
#include "frictune/friction/effect.h"
#include "scratch_files.h"
#include "test_support.h"

namespace frictune {
namespace {

using testing::ReadJson;
using testing::TempPath;
using testing::CommandResult;
using testing::Frictune;

std::string Header(const std::string& csv_path) {
  std::ifstream csv(csv_path);
  for (std::string line; std::getline(csv, line);) {
    if (!line.empty() && line[0] != '#') return line;
  }
  return "";
}

// The contract's simulate metrics are all present and finite.
void ExpectFiniteMetrics(const nlohmann::json& run) {
  const nlohmann::json& metrics = run["metrics"];
  for (const char* key : {"convergence_time", "iae", "max_abs_current", "chattering"}) {
    ASSERT_TRUE(metrics[key].is_number()) << key << " " << metrics.dump();
    EXPECT_TRUE(std::isfinite(metrics[key].get<double>())) << key;
  }
}

TEST(EffectsCli, ListsEveryEffectWithItsParametersColumnsAndPhysics) {
  const std::string json_path = TempPath("effects.json");
  const CommandResult run = Frictune("effects --json " + json_path);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json json = ReadJson(json_path);
  ASSERT_EQ(json["effects"].size(), EffectLibrary().size());
  for (std::size_t i = 0; i < EffectLibrary().size(); ++i) {
    const EffectInfo& info = EffectLibrary()[i];
    const nlohmann::json& effect = json["effects"][i];
    EXPECT_EQ(effect["name"], info.name);
    EXPECT_EQ(effect["columns"].get<std::vector<std::string>>(), info.columns);
    EXPECT_FALSE(effect["physics"].get<std::string>().empty());
    ASSERT_FALSE(effect["parameters"].empty()) << info.name;
    for (const nlohmann::json& parameter : effect["parameters"]) {
      EXPECT_FALSE(parameter["unit"].get<std::string>().empty());
      EXPECT_LT(parameter["lower"].get<double>(), parameter["upper"].get<double>());
      // The terminal list names the parameter too.
      EXPECT_NE(run.output.find(parameter["name"].get<std::string>()), std::string::npos);
    }
    EXPECT_NE(run.output.find(info.name + ": " + info.physics), std::string::npos) << info.name;
  }
}

// Bounds scale with the data given: the drag bound is 2 tau / v_max^2 of that file.
TEST(EffectsCli, BoundsScaleWithTheDataGiven) {
  const std::string json_path = TempPath("effects_scaled.json");
  const CommandResult run = Frictune("effects --data " + testing::Table2SweepPath() + " --json " +
                                     json_path);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json json = ReadJson(json_path);
  for (const nlohmann::json& effect : json["effects"]) {
    if (effect["name"] != "quadratic-viscous") continue;
    // tau = max |torque| of the sweep, near Fc_pos + 5 sigma_pos = 11.97 N*m at +5 rad/s
    // (plus the noise of 0.02 N*m), v_max = 5 rad/s: the bound is 2 tau / 25.
    const double upper = effect["parameters"][0]["upper"];
    EXPECT_GT(upper, 2.0 * 11.87 / 25.0);
    EXPECT_LT(upper, 2.0 * 12.07 / 25.0);
  }
}

TEST(GenerateEffectsCli, WritesTheColumnsTheEffectsNeedAndRecordsTheModel) {
  const std::string csv = TempPath("ripple.csv"), json_path = TempPath("ripple.json");
  const CommandResult run = Frictune(
      "generate --effect position-ripple:harmonics=3,ripple_a1=0.3 --effect quadratic-viscous "
      "--speeds log:0.05:2:10 --samples-per-speed 20 --sample-time 0.01 --temperature 20:40 "
      "--noise 0.01 -o " + csv + " --json " + json_path);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(Header(csv), "speed,torque,position,temperature");
  const nlohmann::json json = ReadJson(json_path);
  EXPECT_EQ(json["model"], (nlohmann::json{"quadratic-viscous", "position-ripple"}));
  EXPECT_EQ(json["effect_options"]["position-ripple"]["harmonics"], 3);
  EXPECT_EQ(json["params"]["ripple_a1"], 0.3);
  EXPECT_TRUE(json["params"].contains("ripple_b3"));
  EXPECT_GT(json["params"]["cq_pos"].get<double>(), 0.0);  // the default drag
  EXPECT_EQ(json["rows"], 400);
  EXPECT_EQ(json["motion"]["samples_per_speed"], 20);
}

TEST(GenerateEffectsCli, TimeOrderedMotionsWriteTimeAndWarnWhatTheDataCannotShow) {
  const std::string csv = TempPath("warm.csv");
  const CommandResult reversals = Frictune("generate --effect lugre --motion reversals "
                                           "--duration 1 --peak-speed 0.5 -o " + csv);
  ASSERT_EQ(reversals.exit_code, 0) << reversals.output;
  EXPECT_EQ(Header(csv), "speed,torque,time");
  // A temperature effect on a log at one temperature: a warning that names the signal.
  const CommandResult constant = Frictune("generate --effect temperature -o " + csv);
  ASSERT_EQ(constant.exit_code, 0) << constant.output;
  EXPECT_NE(constant.output.find("warning: temperature is constant"), std::string::npos)
      << constant.output;
  // Inertia on a sweep, whose speeds are steady-state runs: the acceleration, not written
  // (the log has only time), is zero throughout, and the warning says so.
  const CommandResult steady = Frictune("generate --effect inertia -o " + csv);
  ASSERT_EQ(steady.exit_code, 0) << steady.output;
  EXPECT_EQ(Header(csv), "speed,torque,time");
  EXPECT_NE(steady.output.find("warning: acceleration is constant"), std::string::npos)
      << steady.output;
  const CommandResult moving = Frictune("generate --effect inertia --motion sinusoid -o " + csv);
  ASSERT_EQ(moving.exit_code, 0) << moving.output;
  EXPECT_EQ(moving.output.find("warning"), std::string::npos) << moving.output;
}

// An effect's parameter that the model cannot be evaluated with (a ripple of period 0,
// bristles of no stiffness) is a bad value, not a log of NaN torques; so is an effect
// named twice.
TEST(GenerateEffectsCli, ParametersOutsideTheirPhysicalRangeExitTwo) {
  const std::string csv = TempPath("unphysical.csv");
  for (const auto& [effect, expected] : std::vector<std::pair<std::string, std::string>>{
           {"position-ripple:ripple_period=0", "ripple_period (period of the ripple in "
                                               "position) must be > 0 and finite, while 0"},
           {"position-ripple:ripple_period=-0.5", "ripple_period"},
           {"lugre:sigma0=0", "sigma0 (bristle stiffness) must be > 0"},
           {"lugre:sigma1=-100", "sigma1 (bristle damping) must be >= 0"},
           {"stribeck-exponent:delta_pos=0", "delta_pos"},
           {"quadratic-viscous --effect quadratic-viscous", "quadratic-viscous"}}) {
    const CommandResult result =
        Frictune("generate --effect " + effect + " --columns position,time -o " + csv);
    EXPECT_EQ(result.exit_code, 2) << effect;
    EXPECT_NE(result.output.find("--effect"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find(expected), std::string::npos) << effect << ": " << result.output;
  }
}

// Every bad command-line value exits 2 and names the option and the value.
TEST(GenerateEffectsCli, BadValuesExitTwoNamingTheOptionAndValue) {
  const std::string csv = TempPath("bad.csv");
  for (const auto& [arguments, named] : std::vector<std::pair<std::string, std::string>>{
           {"--effect friction-of-the-gods", "friction-of-the-gods"},
           {"--effect position-ripple:harmonics=11", "harmonics"},
           {"--effect quadratic-viscous:cq=1", "cq"},
           {"--effect quadratic-viscous:cq_pos=abc", "cq_pos=abc"},
           {"--motion spiral", "spiral"},
           {"--temperature 20:hot", "hot"},
           {"--temperature -300:20", "above absolute zero (-273.15)"},
           {"--effect temperature:reference=-274", "absolute zero"},
           {"--loads 1,-2", "-2"},
           {"--loads 1,,2", "1,,2"},
           {"--columns time,colour", "colour"},
           {"--sample-time 0", "--sample-time"},
           {"--samples-per-speed 0", "--samples-per-speed"},
           {"--repeats 0", "--repeats"},
           {"--duration 3", "--duration"},
           {"--motion sinusoid --speeds log:1:2:3", "--speeds"},
       }) {
    const CommandResult run = Frictune("generate " + arguments + " -o " + csv);
    EXPECT_EQ(run.exit_code, 2) << arguments << "\n" << run.output;
    EXPECT_NE(run.output.find(named), std::string::npos) << arguments << "\n" << run.output;
  }
  EXPECT_FALSE(std::filesystem::exists(csv));
}

TEST(GenerateEffectsCli, AddingAnEffectWhoseColumnIsAbsentExitsOne) {
  const CommandResult run =
      Frictune("identify " + testing::Table2SweepPath() + " --add position-ripple --method separable");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("position-ripple"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("'position'"), std::string::npos) << run.output;
}

// Data at one temperature cannot determine the temperature coefficients: identify warns,
// and the table flags them in words.
TEST(GenerateEffectsCli, IdentifyWarnsAndFlagsWhatOneTemperatureCannotDetermine) {
  const std::string csv = TempPath("one_temperature.csv");
  ASSERT_EQ(Frictune("generate --samples-per-speed 3 --columns temperature --noise 0.02 -o " + csv)
                .exit_code,
            0);
  const CommandResult run = Frictune("identify " + csv + " --add temperature --method separable");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("warning: " + csv + ": the data hold one temperature"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("poorly identified: kv_temp: the data hold a single temperature"),
            std::string::npos)
      << run.output;
}

// identify --json, then generate --params and simulate --friction read the same model and
// parameters back.
TEST(GenerateEffectsCli, FitFileRoundTripsThroughGenerateAndSimulate) {
  const std::string csv = TempPath("trip.csv"), fit = TempPath("trip_fit.json"),
                    again = TempPath("trip_again.csv"), record = TempPath("trip_gen.json"),
                    sim = TempPath("trip_sim.json");
  ASSERT_EQ(Frictune("generate --effect position-ripple --effect quadratic-viscous "
                     "--speeds log:0.05:2:10 --samples-per-speed 15 --sample-time 0.02 "
                     "--noise 0.02 --seed 3 -o " + csv).exit_code, 0);
  const CommandResult identify = Frictune("identify " + csv + " --add quadratic-viscous,"
                                          "position-ripple --method separable --json " + fit);
  ASSERT_EQ(identify.exit_code, 0) << identify.output;
  const CommandResult generate = Frictune("generate --params " + fit + " -o " + again +
                                          " --json " + record);
  ASSERT_EQ(generate.exit_code, 0) << generate.output;
  const nlohmann::json fitted = ReadJson(fit), written = ReadJson(record);
  EXPECT_EQ(written["model"], fitted["model"]);
  EXPECT_EQ(written["params"], fitted["params"]);
  // The fit names the position column, so generate writes it again.
  EXPECT_EQ(Header(again), "speed,torque,position");

  const CommandResult simulate = Frictune("simulate --config " +
                                          testing::SourcePath("data/picking_manipulator.json") +
                                          " --friction " + fit + " --duration 1 --json " + sim);
  ASSERT_EQ(simulate.exit_code, 0) << simulate.output;
  ExpectFiniteMetrics(ReadJson(sim));
}

// A one-branch sweep leaves the other branch null in the fit file; read back, that branch
// mirrors the fitted one (with a warning) and the effects come back too.
TEST(GenerateEffectsCli, OneBranchFitWithNullsReadsBack) {
  const std::string csv = TempPath("one.csv"), fit = TempPath("one_fit.json"),
                    record = TempPath("one_gen.json");
  ASSERT_EQ(Frictune("generate --effect quadratic-viscous --speeds 0.05,0.1,0.2,0.5,1,1.5,2,3,4,5 "
                     "--samples-per-speed 5 --noise 0.01 -o " + csv).exit_code, 0);
  const CommandResult identify = Frictune("identify " + csv +
                                          " --add quadratic-viscous --method separable --json " + fit);
  ASSERT_EQ(identify.exit_code, 0) << identify.output;
  const nlohmann::json fitted = ReadJson(fit);
  ASSERT_TRUE(fitted["params"]["cq_neg"].is_null()) << fitted["params"].dump();
  const CommandResult generate = Frictune("generate --params " + fit + " -o " + csv +
                                          " --json " + record);
  ASSERT_EQ(generate.exit_code, 0) << generate.output;
  EXPECT_NE(generate.output.find("warning"), std::string::npos) << generate.output;
  const nlohmann::json params = ReadJson(record)["params"];
  EXPECT_EQ(params["cq_neg"], fitted["params"]["cq_pos"]);
  EXPECT_EQ(params["Fc_neg"], fitted["params"]["Fc_pos"]);
  EXPECT_EQ(ReadJson(record)["model"], fitted["model"]);
}

// LuGre in the plant: simulate runs with a fit file that carries it, and its metrics are
// finite.
TEST(GenerateEffectsCli, SimulateRunsWithALugreFit) {
  const std::string fit = TempPath("lugre_fit.json"), sim = TempPath("lugre_sim.json");
  {
    nlohmann::json params = {{"Fc_pos", 7.2401}, {"Fs_pos", 6.0127}, {"vs_pos", 0.3660},
                             {"sigma_pos", 0.9460}, {"Fc_neg", 0.3102}, {"Fs_neg", 6.2149},
                             {"vs_neg", 1.2681}, {"sigma_neg", 1.7982}, {"sigma0", 6000.0},
                             {"sigma1", 6.0}};
    std::ofstream(fit) << nlohmann::json{{"model", {"lugre"}}, {"params", params}}.dump();
  }
  const CommandResult simulate = Frictune("simulate --config " +
                                          testing::SourcePath("data/picking_manipulator.json") +
                                          " --friction " + fit + " --duration 1 --json " + sim);
  ASSERT_EQ(simulate.exit_code, 0) << simulate.output;
  ExpectFiniteMetrics(ReadJson(sim));
}

}  // namespace
}  // namespace frictune
