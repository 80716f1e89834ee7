// The measurement CSV reader on arbitrary bytes: it either returns measurements that keep
// the reader's promises or throws DataError (std::invalid_argument); never anything else.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "frictune/data/csv_reader.h"

namespace {

void Require(bool condition) {
  if (!condition) std::abort();  // a broken promise is a crash the fuzzer reports
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const bool flip : {false, true}) {
    std::vector<std::string> warnings;
    try {
      const frictune::Measurements m =
          frictune::ParseMeasurementsCsv(text, "fuzz.csv", frictune::Drive{}, &warnings, {flip});
      Require(m.size() > 0 && m.torque.size() == m.size() && m.line.size() == m.size());
      int previous_line = 0;
      for (std::size_t r = 0; r < m.size(); ++r) {
        Require(std::isfinite(m.speed[r]) && m.speed[r] != 0.0 && std::isfinite(m.torque[r]));
        Require(m.line[r] > previous_line);
        previous_line = m.line[r];
      }
      for (const auto& [name, values] : m.signals) {
        Require(!name.empty() && values.size() == m.size());
        for (double value : values) Require(std::isfinite(value));
      }
    } catch (const frictune::DataError& error) {
      Require(std::string(error.what()).rfind("fuzz.csv", 0) == 0);
    }
  }
  return 0;
}
