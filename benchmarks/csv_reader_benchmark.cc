// The measurement CSV reader on a million-row sweep (speed, torque and a temperature
// column, as a drive logger writes them): time per file and peak heap per byte of file.
// Target: under 2 s, with memory a small multiple of the file's size.

#include <benchmark/benchmark.h>
#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <random>
#include <string>

#include "frictune/data/csv_reader.h"

namespace {

// Heap in use and its peak, counted by the replaced operator new and delete below with
// the allocator's own block sizes.
std::atomic<long long> heap_in_use{0};
std::atomic<long long> heap_peak{0};

long long ResetPeak() {
  heap_peak = heap_in_use.load();
  return heap_peak;
}

constexpr int kRows = 1'000'000;

const std::string& MillionRowText() {
  static const std::string text = [] {
    frictune::Measurements data;
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> speed(-5.0, 5.0);
    std::normal_distribution<double> noise(0.0, 0.02);
    for (int r = 0; r < kRows; ++r) {
      double v = speed(rng);
      if (v == 0.0) v = 1.0;
      data.speed.push_back(v);
      data.torque.push_back((v > 0 ? 7.0 : -6.0) + 0.9 * v + noise(rng));
      data.line.push_back(0);
    }
    data.signals["temperature"].assign(kRows, 31.5);
    return frictune::FormatMeasurementsCsv(data, {"one million rows"});
  }();
  return text;
}

void ReportMemory(benchmark::State& state, long long baseline, std::size_t file_bytes) {
  state.counters["file_MB"] = static_cast<double>(file_bytes) / 1e6;
  state.counters["peak_heap/file"] =
      static_cast<double>(heap_peak.load() - baseline) / static_cast<double>(file_bytes);
  state.counters["rows/s"] =
      benchmark::Counter(static_cast<double>(kRows), benchmark::Counter::kIsIterationInvariantRate);
}

// From text already in memory: the reader's own work and memory.
void BM_ParseMillionRows(benchmark::State& state) {
  const std::string& text = MillionRowText();
  long long baseline = 0;
  for (auto _ : state) {
    baseline = ResetPeak();
    const frictune::Measurements data =
        frictune::ParseMeasurementsCsv(text, "million.csv", frictune::Drive{}, nullptr);
    benchmark::DoNotOptimize(data.torque.data());
  }
  ReportMemory(state, baseline, text.size());
}

// From a file, as the command reads it: the text itself is part of the peak.
void BM_ReadMillionRowFile(benchmark::State& state) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "frictune_million_rows.csv").string();
  std::ofstream(path, std::ios::binary) << MillionRowText();
  long long baseline = 0;
  for (auto _ : state) {
    baseline = ResetPeak();
    const frictune::Measurements data =
        frictune::ReadMeasurementsCsv(path, frictune::Drive{}, nullptr);
    benchmark::DoNotOptimize(data.torque.data());
  }
  ReportMemory(state, baseline, MillionRowText().size());
  std::filesystem::remove(path);
}

BENCHMARK(BM_ParseMillionRows)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadMillionRowFile)->Unit(benchmark::kMillisecond);

void Count(void* block) {
  if (!block) throw std::bad_alloc();
  const long long now = heap_in_use += static_cast<long long>(malloc_usable_size(block));
  long long peak = heap_peak.load();
  while (now > peak && !heap_peak.compare_exchange_weak(peak, now)) {
  }
}

}  // namespace

void* operator new(std::size_t size) {
  void* block = std::malloc(size);
  Count(block);
  return block;
}
void operator delete(void* block) noexcept {
  if (!block) return;
  heap_in_use -= static_cast<long long>(malloc_usable_size(block));
  std::free(block);
}
void operator delete(void* block, std::size_t) noexcept { operator delete(block); }

BENCHMARK_MAIN();
