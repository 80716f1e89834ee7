// A fleet of 10,000 joints, each a 100-row constant-speed sweep with a reference fit,
// through the frictune command end to end: `frictune batch --method separable` on all
// joints, then `frictune merge` to JSON and CSV. The logs and the references are made
// once before timing (they are the fleet's input, not its work). Side by side in one run:
// one job against one per core, and a rerun in which every joint is up to date. Wall time
// is the figure; `commands_cpu_s` is the CPU time the commands themselves used.

#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "frictune/data/csv_reader.h"
#include "frictune/data/speed_sweep.h"
#include "frictune/friction/synthetic.h"
#include "frictune/friction/stribeck.h"

namespace frictune {
namespace {

constexpr int kJoints = 10000;

const std::filesystem::path& Folder() {
  static const std::filesystem::path folder =
      std::filesystem::temp_directory_path() /
      ("frictune_fleet_benchmark_" + std::to_string(::getpid()));
  return folder;
}

void Run(const std::string& arguments) {
  const std::string command = std::string(FRICTUNE_CLI) + " " + arguments + " > /dev/null";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("failed: " + command);
}

// The fleet's logs (the paper's Table 2 joint, each log with its own noise) and their
// reference fits, made by a batch over last year's logs.
void MakeFleet() {
  const std::filesystem::path& folder = Folder();
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder / "logs");
  SyntheticMotion motion;
  motion.speeds = ParseSpeedSweep("log:0.02:5:50");
  std::ofstream before(folder / "before.csv");
  std::ofstream now(folder / "now.csv");
  before << "joint,data\n";
  now << "joint,data,reference\n";
  for (int j = 0; j < kJoints; ++j) {
    const std::string id = "joint" + std::to_string(j);
    for (const char* year : {"before", "now"}) {
      const std::uint64_t seed = 2 * j + (year[0] == 'n');
      std::ofstream(folder / "logs" / (id + "_" + year + ".csv")) << FormatMeasurementsCsv(
          GenerateMeasurements(PaperTable2Model(), motion, 0.02, seed), {});
    }
    before << id << ",logs/" << id << "_before.csv\n";
    now << id << ",logs/" << id << "_now.csv,references/" << id << ".json\n";
  }
  before.close();
  now.close();
  Run("batch " + (folder / "before.csv").string() + " --out " + (folder / "references").string() +
      " --method separable --quiet");
}

// CPU seconds (user + system) of every finished child process so far.
double ChildrenCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
         1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// Batch and merge of the whole fleet, from an empty result folder (or, with `resume`,
// over the results of the previous run, all up to date).
void BM_FleetBatchAndMerge(benchmark::State& state, int jobs, bool resume) {
  const std::filesystem::path& folder = Folder();
  const std::string results = (folder / ("results_jobs" + std::to_string(jobs))).string();
  if (resume) {
    Run("batch " + (folder / "now.csv").string() + " --out " + results +
        " --method separable --quiet --jobs " + std::to_string(jobs));
  }
  const double cpu_before = ChildrenCpuSeconds();
  for (auto _ : state) {
    if (!resume) {
      state.PauseTiming();
      std::filesystem::remove_all(results);
      state.ResumeTiming();
    }
    Run("batch " + (folder / "now.csv").string() + " --out " + results +
        " --method separable --quiet --jobs " + std::to_string(jobs));
    Run("merge " + results + " --json " + results + ".json --csv " + results + ".csv");
  }
  // The commands' own CPU time: on a shared machine it tells the work from the waiting.
  state.counters["commands_cpu_s"] = ChildrenCpuSeconds() - cpu_before;
  state.counters["joints"] = kJoints;
  state.counters["joints_per_s"] =
      benchmark::Counter(kJoints, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK_CAPTURE(BM_FleetBatchAndMerge, one_job, 1, false)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_FleetBatchAndMerge, all_cores, 0, false)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_FleetBatchAndMerge, all_cores_up_to_date, 0, true)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
}  // namespace frictune

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  frictune::MakeFleet();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::filesystem::remove_all(frictune::Folder());
  return 0;
}
