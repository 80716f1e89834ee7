// End-to-end tests of frictune batch and merge on a synthetic fleet with a known drift.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "apps/run_frictune.h"
#include "scratch_files.h"
#include "frictune/data/csv_reader.h"
#include "frictune/data/speed_sweep.h"
#include "frictune/friction/model_json.h"
#include "frictune/friction/synthetic.h"
#include "frictune/report/fit_json.h"
#include "test_support.h"

extern char** environ;

namespace frictune {
namespace {

using testing::Frictune;
using testing::ReadText;
using testing::ScratchFolder;
using testing::WriteText;

constexpr int kJoints = 200;
// Every fifth joint has worn: its Coulomb and viscous terms of both directions rose by
// kWear, far beyond what 0.02 N*m of noise on 100 rows can fake.
constexpr double kWear = 0.25;
bool Drifted(int joint) { return joint % 5 == 0; }
std::string JointId(int joint) {
  char id[16];
  std::snprintf(id, sizeof id, "j%03d", joint);
  return id;
}

// The joint's friction: the paper's Table 2 with the magnitudes scaled by a factor in
// [0.8, 1.2) that differs from joint to joint, and worn when `worn`.
StribeckParameters JointParameters(int joint, bool worn) {
  const double scale = 0.8 + 0.4 * ((joint * 37) % 100) / 100.0;
  const StribeckParameters paper = StribeckParameters::PaperTable2();
  const std::vector<std::string> names = FrictionModel().ParameterNames();
  nlohmann::json params;
  for (int i = 0; i < StribeckParameters::kSize; ++i) params[names[i]] = paper[i];
  for (const char* name : {"Fc_pos", "Fs_pos", "sigma_pos", "Fc_neg", "Fs_neg", "sigma_neg"}) {
    params[name] = scale * params[name].get<double>();
  }
  if (worn) {
    for (const char* name : {"Fc_pos", "sigma_pos", "Fc_neg", "sigma_neg"}) {
      params[name] = (1.0 + kWear) * params[name].get<double>();
    }
  }
  StribeckParameters joint_params;
  const std::vector<double> read =
      ParameterizedModelFromJson(params, "joint " + JointId(joint)).params;
  std::copy(read.begin(), read.end(), joint_params.values.begin());
  return joint_params;
}

void WriteSweep(const std::string& path, const StribeckParameters& params, std::uint64_t seed) {
  const Measurements data = testing::StribeckSweep(params, "log:0.02:5:50", 0.02, seed);
  WriteText(path, FormatMeasurementsCsv(data, {"synthetic fleet joint"}));
}

std::size_t CountRecords(const std::string& folder) {
  std::size_t count = 0;
  for (const auto& item : std::filesystem::directory_iterator(folder)) {
    count += item.path().extension() == ".json";
  }
  return count;
}

// A fleet made once for the suite: last year's logs identified into reference records,
// this year's logs, and a manifest of this year's logs against those references.
class FleetCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new ScratchFolder("fleet_cli");
    std::filesystem::create_directories(folder_->Path("before"));
    std::filesystem::create_directories(folder_->Path("now"));
    std::string before = "joint,data\n";
    std::string now = "joint,data,reference,robot,axis\n";
    for (int j = 0; j < kJoints; ++j) {
      const std::string id = JointId(j);
      WriteSweep(folder_->Path("before/" + id + ".csv"), JointParameters(j, false), 1000 + j);
      WriteSweep(folder_->Path("now/" + id + ".csv"), JointParameters(j, Drifted(j)), 5000 + j);
      before += id + ",before/" + id + ".csv\n";
      now += id + ",now/" + id + ".csv,references/" + id + ".json,r" + std::to_string(j / 6) + "," +
             std::to_string(j % 6 + 1) + "\n";
    }
    WriteText(folder_->Path("before.csv"), before);
    WriteText(folder_->Path("now.csv"), now);
    const auto run = Frictune("batch " + folder_->Path("before.csv") + " --out " +
                              folder_->Path("references") + " --method separable --quiet");
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  static void TearDownTestSuite() {
    delete folder_;
    folder_ = nullptr;
  }
  static std::string Path(const std::string& relative) { return folder_->Path(relative); }

  static ScratchFolder* folder_;
};
ScratchFolder* FleetCli::folder_ = nullptr;

TEST_F(FleetCli, FourShardsAtOnceMergeToTheUnshardedTableAndFlagTheWornJoints) {
  std::string shards;
  for (int i = 0; i < 4; ++i) {
    shards += std::string(FRICTUNE_CLI) + " batch " + Path("now.csv") + " --out " +
              Path("sharded") + " --method separable --jobs 1 --shard " + std::to_string(i) +
              "/4 > " + Path("shard" + std::to_string(i) + ".log") + " 2>&1 & p" +
              std::to_string(i) + "=$!; ";
  }
  shards += "wait $p0 && wait $p1 && wait $p2 && wait $p3";
  ASSERT_EQ(std::system(shards.c_str()), 0) << ReadText(Path("shard0.log"));
  for (int i = 0; i < 4; ++i) {
    EXPECT_NE(ReadText(Path("shard" + std::to_string(i) + ".log")).find("50 joints: 50 computed"),
              std::string::npos);
  }
  const auto whole = Frictune("batch " + Path("now.csv") + " --out " + Path("whole") +
                              " --method separable --jobs 2 --quiet");
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  for (const char* name : {"sharded", "whole"}) {
    const auto merge =
        Frictune(std::string("merge ") + Path(name) + " --json " +
                 Path(std::string(name) + ".json") + " --csv " + Path(std::string(name) + ".csv"));
    ASSERT_EQ(merge.exit_code, 0) << merge.output;
  }
  EXPECT_EQ(ReadText(Path("sharded.json")), ReadText(Path("whole.json")));
  EXPECT_EQ(ReadText(Path("sharded.csv")), ReadText(Path("whole.csv")));

  const nlohmann::json fleet = nlohmann::json::parse(ReadText(Path("whole.json")));
  ASSERT_EQ(fleet["joints"].size(), static_cast<std::size_t>(kJoints));
  int worn_flagged = 0;
  int false_flags = 0;
  bool flagged_block = true;
  for (const auto& joint : fleet["joints"]) {
    EXPECT_TRUE(joint["error"].is_null()) << joint["error"];
    const int j = std::stoi(joint["joint"].get<std::string>().substr(1));
    const bool flagged = joint["flagged"].get<bool>();
    if (!flagged) flagged_block = false;
    EXPECT_FALSE(flagged && !flagged_block) << "flagged joint after an unflagged one";
    if (Drifted(j)) {
      worn_flagged += flagged;
      // The Coulomb term on the positive side rose by kWear: its measured change agrees.
      const auto& fc = joint["drift"]["Fc_pos"];
      EXPECT_NEAR(fc["relative"].get<double>(), kWear, 0.05) << joint["joint"];
    } else {
      false_flags += flagged;
    }
  }
  const int worn = kJoints / 5;
  std::cout << "fleet of " << kJoints << ": " << worn_flagged << " of " << worn
            << " worn joints flagged, " << false_flags << " of " << kJoints - worn << " others\n";
  EXPECT_GE(worn_flagged, static_cast<int>(std::ceil(0.95 * worn)));
  EXPECT_LE(false_flags, static_cast<int>(0.05 * (kJoints - worn)));
  EXPECT_EQ(fleet["summary"]["flagged"], worn_flagged + false_flags);
  EXPECT_EQ(fleet["joints"][0]["metadata"]["robot"].get<std::string>()[0], 'r');
}

// Starts frictune with `arguments`, its output discarded; returns its process id.
pid_t Spawn(const std::vector<std::string>& arguments) {
  std::vector<char*> argv;
  std::string program = FRICTUNE_CLI;
  argv.push_back(program.data());
  std::vector<std::string> copies = arguments;
  for (auto& argument : copies) argv.push_back(argument.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int failed = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return failed ? -1 : pid;
}

TEST_F(FleetCli, AKilledShardResumesWithoutRedoingItsJointsAndRedoesAChangedLog) {
  // A GA slow enough per joint that the shard can be killed halfway.
  const std::vector<std::string> run = {
      "batch",         Path("now.csv"),
      "--out",         Path("killed"),
      "--shard",       "1/5",
      "--jobs",        "1",
      "--method",      "ga",
      "--population",  "20",
      "--generations", ::frictune::testing::kSanitized ? "20" : "300",
      "--threads",     "1",
      "--quiet"};
  const pid_t pid = Spawn(run);
  ASSERT_GT(pid, 0);
  std::filesystem::create_directories(Path("killed"));
  const auto started = std::chrono::steady_clock::now();
  while (CountRecords(Path("killed")) < 8 &&
         std::chrono::steady_clock::now() - started < std::chrono::seconds(120)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the shard finished before it could be killed";
  const std::size_t done = CountRecords(Path("killed"));
  ASSERT_GE(done, 8u);
  ASSERT_LT(done, 40u);
  // Merged against the manifest, every joint without a record yet is a failed row.
  const auto partial = Frictune("merge " + Path("killed") + " --manifest " + Path("now.csv") +
                                " --json " + Path("partial.json"));
  ASSERT_EQ(partial.exit_code, 0) << partial.output;
  const nlohmann::json table = nlohmann::json::parse(ReadText(Path("partial.json")));
  ASSERT_EQ(table["joints"].size(), static_cast<std::size_t>(kJoints));
  std::size_t pending = 0;
  for (const auto& joint : table["joints"]) {
    pending += joint["error"].is_string() &&
               joint["error"].get<std::string>().find("no result yet") != std::string::npos;
  }
  EXPECT_EQ(pending, kJoints - done);

  std::map<std::string, std::filesystem::file_time_type> written;
  for (const auto& item : std::filesystem::directory_iterator(Path("killed"))) {
    if (item.path().extension() == ".json") written[item.path().string()] = item.last_write_time();
  }

  std::string arguments;
  for (const auto& argument : run) arguments += argument + " ";
  const auto resumed = Frictune(arguments);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("40 joints: " + std::to_string(40 - done) +
                                " computed (0 failed), " + std::to_string(done) + " up to date"),
            std::string::npos)
      << resumed.output;
  EXPECT_EQ(CountRecords(Path("killed")), 40u);
  for (const auto& [path, time] : written) {
    EXPECT_EQ(std::filesystem::last_write_time(path), time) << path << " was redone";
  }

  // Joint 1 is the first of shard 1/5; a new measurement of it is identified again.
  const std::string changed = Path("killed/" + JointId(1) + ".json");
  const std::string hash = nlohmann::json::parse(ReadText(changed))["input"]["data_hash"];
  WriteSweep(Path("now/" + JointId(1) + ".csv"), JointParameters(1, false), 9001);
  const auto again = Frictune(arguments);
  EXPECT_NE(again.output.find("40 joints: 1 computed (0 failed), 39 up to date"), std::string::npos)
      << again.output;
  EXPECT_NE(nlohmann::json::parse(ReadText(changed))["input"]["data_hash"], hash);
  WriteSweep(Path("now/" + JointId(1) + ".csv"), JointParameters(1, false), 5001);
}

nlohmann::json WithoutTimes(nlohmann::json record) {
  record["result"].erase("seconds");
  for (auto& stage : record["result"]["stages"]) stage.erase("seconds");
  return record;
}

TEST_F(FleetCli, JointsInParallelGiveTheResultsOfOneAtATime) {
  const std::string common = "batch " + Path("now.csv") + " --shard 0/50 --method ga+ceres " +
                             "--population 24 --generations 30 --quiet --seed 11";
  const auto serial = Frictune(common + " --out " + Path("serial") + " --jobs 1 --threads 2");
  const auto parallel = Frictune(common + " --out " + Path("parallel") + " --jobs 2");
  ASSERT_EQ(serial.exit_code, 0) << serial.output;
  ASSERT_EQ(parallel.exit_code, 0) << parallel.output;
  for (int j = 0; j < kJoints; j += 50) {
    const std::string name = JointId(j) + ".json";
    EXPECT_EQ(WithoutTimes(nlohmann::json::parse(ReadText(Path("serial/" + name)))),
              WithoutTimes(nlohmann::json::parse(ReadText(Path("parallel/" + name)))))
        << name;
  }
}

// The seed decides nothing of a deterministic method's result, so a new --seed leaves
// its records current; for the GA it decides the result, so the records are redone.
TEST_F(FleetCli, ANewSeedRedoesOnlyTheResultsItDecides) {
  const std::string common = "batch " + Path("now.csv") + " --shard 0/100 --quiet --jobs 2 ";
  const std::string separable = common + "--method separable --out " + Path("exact");
  ASSERT_EQ(Frictune(separable + " --seed 1").exit_code, 0);
  const auto reseeded = Frictune(separable + " --seed 2");
  EXPECT_NE(reseeded.output.find("2 joints: 0 computed (0 failed), 2 up to date"),
            std::string::npos)
      << reseeded.output;
  const std::string ga = common + "--method ga --population 20 --generations 20 --out " + Path("ga");
  ASSERT_EQ(Frictune(ga + " --seed 1").exit_code, 0);
  const auto ga_reseeded = Frictune(ga + " --seed 2");
  EXPECT_NE(ga_reseeded.output.find("2 joints: 2 computed (0 failed), 0 up to date"),
            std::string::npos)
      << ga_reseeded.output;
}

TEST_F(FleetCli, BadRowsGetErrorRecordsWithTheirReasonAndTheBatchGoesOn) {
  WriteText(Path("bad.csv"),
            "joint,data,reference\n"
            "ok,now/j001.csv,references/j001.json\n"
            "gone,now/nothing.csv,\n"
            "twice,now/j002.csv,\n"
            "twice,now/j003.csv,\n"
            "badref,now/j004.csv,now/j004.csv\n"
            "noref,now/j005.csv,references/nothing.json\n");
  const auto batch = Frictune("batch " + Path("bad.csv") + " --out " + Path("bad") +
                              " --method separable --quiet");
  ASSERT_EQ(batch.exit_code, 0) << batch.output;
  EXPECT_NE(batch.output.find("5 joints: 5 computed (4 failed)"), std::string::npos)
      << batch.output;
  const auto merge = Frictune("merge " + Path("bad") + " --json " + Path("bad.json"));
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  std::map<std::string, nlohmann::json> errors;
  const nlohmann::json fleet = nlohmann::json::parse(ReadText(Path("bad.json")));
  for (const auto& joint : fleet["joints"]) errors[joint["joint"]] = joint["error"];
  ASSERT_EQ(errors.size(), 5u) << ReadText(Path("bad.json"));
  EXPECT_TRUE(errors.at("ok").is_null());
  EXPECT_NE(errors.at("gone").get<std::string>().find("nothing.csv: cannot open file"),
            std::string::npos);
  EXPECT_NE(errors.at("twice").get<std::string>().find("is on lines 4 and 5"), std::string::npos);
  EXPECT_NE(errors.at("badref").get<std::string>().find("j004.csv: not valid JSON"),
            std::string::npos);
  EXPECT_NE(errors.at("noref").get<std::string>().find("nothing.json: cannot open file"),
            std::string::npos);
}

// A diagnosed fleet: ten of this year's joints against their references (j000 and j005
// worn) and four whose logs hide a quadratic drag. Merge names the drag where it is hidden
// and nothing elsewhere, and flags the worn joints from the diagnosed base fits' standard
// errors as it does from identify's.
TEST_F(FleetCli, ADiagnosedFleetNamesTheMissingEffectAndStillFlagsDrift) {
  std::filesystem::create_directories(Path("drag"));
  std::string manifest = "joint,data,reference\n";
  for (int j = 0; j < 10; ++j) {
    manifest += JointId(j) + ",now/" + JointId(j) + ".csv,references/" + JointId(j) + ".json\n";
  }
  SyntheticMotion sweep;
  sweep.speeds = ParseSpeedSweep("log:0.02:5:50");
  const ParameterizedModel drag = WithHiddenEffects(
      PaperTable2Model(), {ParseHiddenEffect("quadratic-viscous:cq_pos=0.3,cq_neg=0.3")}, SizesOf(sweep));
  for (int j = 0; j < 4; ++j) {
    const std::string id = "drag" + std::to_string(j);
    WriteText(Path("drag/" + id + ".csv"),
              FormatMeasurementsCsv(GenerateMeasurements(drag, sweep, 0.02, 300 + j), {}));
    manifest += id + ",drag/" + id + ".csv,\n";
  }
  WriteText(Path("diagnose.csv"), manifest);
  for (const char* shard : {"0/2", "1/2"}) {
    const auto run = Frictune("batch " + Path("diagnose.csv") + " --out " + Path("diagnosed") +
                              " --command diagnose --shard " + shard + " --quiet");
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  const auto merge = Frictune("merge " + Path("diagnosed") + " --json " + Path("diagnosed.json"));
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  EXPECT_NE(merge.output.find("missing effect: none 10; quadratic-viscous 4;"), std::string::npos)
      << merge.output;
  const nlohmann::json table = nlohmann::json::parse(ReadText(Path("diagnosed.json")));
  ASSERT_EQ(table.at("joints").size(), 14u);
  for (const nlohmann::json& joint : table.at("joints")) {
    const std::string id = joint.at("joint").get<std::string>();
    SCOPED_TRACE(id);
    EXPECT_EQ(joint.at("command"), "diagnose");
    const bool hidden = id.rfind("drag", 0) == 0;
    EXPECT_EQ(joint.at("missing_effect"),
              hidden ? nlohmann::json("quadratic-viscous") : nlohmann::json(nullptr));
    if (hidden) continue;
    const int j = std::stoi(id.substr(1));
    EXPECT_EQ(joint.at("flagged").get<bool>(), Drifted(j));
    EXPECT_TRUE(joint.at("drift").at("Fc_pos").at("z").is_number());
  }
  // The options of the other command are usage errors naming the option.
  const auto method = Frictune("batch " + Path("diagnose.csv") + " --out " + Path("x") +
                               " --command diagnose --method ga");
  EXPECT_EQ(method.exit_code, 2);
  EXPECT_NE(method.output.find("--method: applies to --command identify"), std::string::npos)
      << method.output;
  const auto model = Frictune("batch " + Path("diagnose.csv") + " --out " + Path("x") +
                              " --model +temperature");
  EXPECT_EQ(model.exit_code, 2);
  EXPECT_NE(model.output.find("--model: applies to --command diagnose"), std::string::npos)
      << model.output;
}

// A record belongs to the manifest row whose files it was computed from. Merged against
// a manifest that points a joint at another log, or after a log or reference changed in
// place, the record is stale: a failed row that says what changed, until batch redoes it.
TEST(FleetCliMerge, ARecordOfOtherFilesThanTheManifestRowsIsStale) {
  ScratchFolder folder("fleet_stale");
  std::filesystem::create_directories(folder.Path("logs"));
  WriteSweep(folder.Path("logs/j1b.csv"), JointParameters(1, false), 11);
  WriteSweep(folder.Path("logs/j3.csv"), JointParameters(3, true), 33);
  WriteSweep(folder.Path("logs/j2.csv"), JointParameters(2, false), 22);
  WriteSweep(folder.Path("logs/k.csv"), JointParameters(4, false), 44);
  WriteText(folder.Path("old.csv"), "joint,data\nj1,logs/j1b.csv\nj2,logs/j2.csv\nk,logs/k.csv\n");
  WriteText(folder.Path("new.csv"), "joint,data\nj1,logs/j3.csv\nj2,logs/j2.csv\nk,logs/k.csv\n");
  const std::string results = folder.Path("results"), json = folder.Path("fleet.json");
  ASSERT_EQ(Frictune("batch " + folder.Path("old.csv") + " --out " + results +
                     " --method separable --quiet").exit_code, 0);
  // k's log is measured again, in place, after its record was written.
  WriteSweep(folder.Path("logs/k.csv"), JointParameters(4, true), 45);

  const auto merge = Frictune("merge " + results + " --manifest " + folder.Path("new.csv") +
                              " --json " + json);
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  EXPECT_NE(merge.output.find("3 joints: 1 analysed, 2 failed (2 stale)"), std::string::npos)
      << merge.output;
  const std::string new_csv = folder.Path("new.csv");
  EXPECT_NE(merge.output.find("j1: " + new_csv + ":2: stale result (computed from logs/j1b.csv, "
                              "not logs/j3.csv); run frictune batch again"),
            std::string::npos) << merge.output;
  EXPECT_NE(merge.output.find("k: " + new_csv + ":4: stale result (logs/k.csv has changed "
                              "since); run frictune batch again"),
            std::string::npos) << merge.output;
  std::map<std::string, nlohmann::json> joints;
  nlohmann::json table = nlohmann::json::parse(ReadText(json));
  for (const auto& joint : table["joints"]) joints[joint["joint"]] = joint;
  EXPECT_EQ(joints["j1"]["stale"], true);
  EXPECT_TRUE(joints["j1"]["rms"].is_null());
  EXPECT_TRUE(joints["j1"]["params"].empty());
  EXPECT_EQ(joints["k"]["stale"], true);
  EXPECT_EQ(joints["j2"]["stale"], false);
  EXPECT_TRUE(joints["j2"]["error"].is_null());
  EXPECT_EQ(table["summary"]["stale"], 2);

  // Once batch has redone them, the records are current again.
  const auto batch = Frictune("batch " + new_csv + " --out " + results + " --method separable --quiet");
  EXPECT_NE(batch.output.find("3 joints: 2 computed (0 failed), 1 up to date"), std::string::npos)
      << batch.output;
  const auto again = Frictune("merge " + results + " --manifest " + new_csv + " --json " + json);
  EXPECT_NE(again.output.find("3 joints: 3 analysed, 0 failed;"), std::string::npos) << again.output;
  table = nlohmann::json::parse(ReadText(json));
  EXPECT_EQ(table["summary"]["stale"], 0);
}

TEST(FleetCliUsage, BadShardsAreUsageErrorsNamingTheValue) {
  const auto outside = Frictune("batch m.csv --out o --shard 4/4");
  EXPECT_EQ(outside.exit_code, 2);
  EXPECT_NE(outside.output.find("--shard 4/4"), std::string::npos) << outside.output;
  const auto no_slurm =
      Frictune("batch m.csv --out o --shard auto");  // the suite does not run inside a job array
  EXPECT_EQ(no_slurm.exit_code, 2);
  EXPECT_NE(no_slurm.output.find("SLURM_ARRAY_TASK_ID is not set"), std::string::npos)
      << no_slurm.output;
  const auto bound = Frictune("batch m.csv --out o --bound Fc_up=0:1");
  EXPECT_EQ(bound.exit_code, 2);
  EXPECT_NE(bound.output.find("--bound Fc_up=0:1"), std::string::npos) << bound.output;
  const auto missing = Frictune("batch /nonexistent/m.csv --out o --method separable");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("/nonexistent/m.csv: cannot open file"), std::string::npos);
  EXPECT_EQ(Frictune("merge /nonexistent/results").exit_code, 1);
}

}  // namespace
}  // namespace frictune
