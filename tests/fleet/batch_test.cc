#include "frictune/fleet/batch.h"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "scratch_files.h"
#include "frictune/fleet/content_hash.h"

namespace frictune {
namespace {

using testing::ReadText;
using testing::ScratchFolder;
using testing::WriteText;

// An analysis that counts its calls and returns the log's length as `rms`; a log that
// says "fail" throws.
JointAnalysis Counting(std::atomic<int>* calls) {
  return [calls](const std::string& text, const std::string& source) {
    ++*calls;
    if (text.find("fail") != std::string::npos) throw std::runtime_error(source + ": no fit");
    return nlohmann::json{{"params", {{"p", 1.0}}}, {"rms", static_cast<double>(text.size())}};
  };
}

nlohmann::json Record(const ResultStore& store, const std::string& joint) {
  return nlohmann::json::parse(ReadText(store.PathOf(joint)));
}

class RunBatchTest : public ::testing::Test {
 protected:
  RunBatchTest() : folder_("batch_test"), store_(folder_.Path("out")) {
    for (const char* joint : {"a", "b", "c", "d"}) {
      WriteText(folder_.Path(std::string(joint) + ".csv"), std::string("log of ") + joint);
    }
    WriteText(folder_.Path("bad.csv"), "fail");
    WriteText(folder_.Path("ref.json"), R"({"params": {"p": 0.5}})");
    WriteText(folder_.Path("broken.json"), "{");
    WriteText(folder_.Path("m.csv"),
              "joint,data,reference,site\n"
              "a,a.csv,ref.json,north\n"
              "b,b.csv,,north\n"
              "c,c.csv,,south\n"
              "d,d.csv,,south\n"
              "bad,bad.csv,,south\n"
              "gone,missing.csv,,south\n"
              "badref,a.csv,broken.json,south\n"
              "b,c.csv,,south\n"
              "short,a.csv\n");
  }
  Manifest manifest() const { return ReadManifest(folder_.Path("m.csv")); }

  ScratchFolder folder_;
  ResultStore store_;
};

TEST_F(RunBatchTest, WritesOneRecordPerJointAndErrorRecordsForBadRows) {
  std::atomic<int> calls{0};
  BatchOptions options;
  options.options = "method=test";
  const BatchProgress done = RunBatch(manifest(), Counting(&calls), store_, options);
  EXPECT_EQ(done.total, 8u);  // nine rows, the repeated id folded into one entry
  EXPECT_EQ(done.computed, 8u);
  EXPECT_EQ(done.failed, 5u);  // b (repeated), bad, gone, badref, short
  EXPECT_EQ(calls.load(), 4);  // a, c, d, bad: the others fail before any analysis

  const nlohmann::json a = Record(store_, "a");
  EXPECT_EQ(a["kind"], kFleetRecordKind);
  EXPECT_EQ(a["result"]["rms"], 8.0);
  EXPECT_EQ(a["metadata"]["site"], "north");
  EXPECT_EQ(a["input"]["data_hash"], ContentHash("log of a"));
  EXPECT_EQ(a["input"]["options"], "method=test");
  EXPECT_EQ(a["reference"]["params"]["p"], 0.5);
  EXPECT_TRUE(a["error"].is_null());

  EXPECT_NE(Record(store_, "b")["error"].get<std::string>().find("is on lines 3 and 9"),
            std::string::npos);
  EXPECT_NE(Record(store_, "bad")["error"].get<std::string>().find("no fit"), std::string::npos);
  EXPECT_NE(Record(store_, "gone")["error"].get<std::string>().find("missing.csv: cannot open"),
            std::string::npos);
  EXPECT_NE(
      Record(store_, "badref")["error"].get<std::string>().find("broken.json: not valid JSON"),
      std::string::npos);
  EXPECT_TRUE(Record(store_, "badref")["result"].is_null());
  EXPECT_NE(Record(store_, "short")["error"].get<std::string>().find("row has 2 cells"),
            std::string::npos);
}

TEST_F(RunBatchTest, ASecondRunSkipsWhatIsCurrentAndRedoesWhatChanged) {
  std::atomic<int> calls{0};
  BatchOptions options;
  RunBatch(manifest(), Counting(&calls), store_, options);
  const int first = calls.load();

  const BatchProgress again = RunBatch(manifest(), Counting(&calls), store_, options);
  EXPECT_EQ(calls.load(), first);
  // Records of bad manifest rows are rewritten each time; the rest is up to date.
  EXPECT_EQ(again.skipped, 6u);
  EXPECT_EQ(again.computed, 2u);

  WriteText(folder_.Path("c.csv"), "log of c, measured again");
  WriteText(folder_.Path("ref.json"), R"({"params": {"p": 0.75}})");
  const BatchProgress changed = RunBatch(manifest(), Counting(&calls), store_, options);
  EXPECT_EQ(calls.load(), first + 2);  // c for its log, a for its reference
  EXPECT_EQ(changed.skipped, 4u);
  EXPECT_EQ(Record(store_, "c")["result"]["rms"], 24.0);
  EXPECT_EQ(Record(store_, "a")["reference"]["params"]["p"], 0.75);

  options.options = "method=other";
  RunBatch(manifest(), Counting(&calls), store_, options);
  EXPECT_EQ(calls.load(), first + 2 + 4);  // other options: every analysis again
}

TEST_F(RunBatchTest, ShardsSplitTheWorkAndTogetherDoAllOfIt) {
  std::atomic<int> calls{0};
  BatchOptions options;
  std::size_t total = 0;
  for (int i = 0; i < 3; ++i) {
    options.shard = Shard{i, 3};
    total += RunBatch(manifest(), Counting(&calls), store_, options).total;
  }
  EXPECT_EQ(total, 8u);
  EXPECT_EQ(calls.load(), 4);
  options.shard = Shard{0, 1};
  EXPECT_EQ(RunBatch(manifest(), Counting(&calls), store_, options).skipped, 6u);
}

TEST_F(RunBatchTest, ResultsDoNotDependOnTheNumberOfJobs) {
  std::atomic<int> calls{0};
  BatchOptions options;
  options.jobs = 1;
  RunBatch(manifest(), Counting(&calls), store_, options);
  const std::string serial = ReadText(store_.PathOf("d"));
  const ResultStore parallel(folder_.Path("parallel"));
  options.jobs = 3;
  RunBatch(manifest(), Counting(&calls), parallel, options);
  EXPECT_EQ(ReadText(parallel.PathOf("d")), serial);
}

// A record that cannot be written (a folder stands where joint c's record goes, which
// even root cannot replace) stops neither the other joints nor the batch: every other
// record is written, and the failure reaches the caller once the batch is done, on one
// job as on three.
TEST_F(RunBatchTest, ARecordThatCannotBeWrittenFailsTheBatchAfterTheOtherJoints) {
  std::filesystem::create_directories(store_.PathOf("c"));
  WriteText(store_.PathOf("c") + "/keep", "a folder, not a record");
  for (int jobs : {1, 3}) {
    std::atomic<int> calls{0};
    BatchOptions options;
    options.jobs = jobs;
    options.options = "jobs=" + std::to_string(jobs);  // every joint is computed again
    try {
      RunBatch(manifest(), Counting(&calls), store_, options);
      ADD_FAILURE() << "no exception on " << jobs << " jobs";
    } catch (const std::runtime_error& error) {
      EXPECT_NE(std::string(error.what()).find(store_.PathOf("c")), std::string::npos) << error.what();
    }
    for (const char* joint : {"a", "b", "d", "bad"}) {
      EXPECT_EQ(Record(store_, joint)["input"]["options"], options.options) << joint << ", " << jobs << " jobs";
    }
  }
}

TEST(BatchOptions, RejectsNegativeJobsAndABadShard) {
  BatchOptions options;
  options.jobs = -1;
  EXPECT_THROW(options.Validate(), std::invalid_argument);
  options = BatchOptions{};
  options.shard = Shard{3, 3};
  EXPECT_THROW(options.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace frictune
