// The small parsers behind command-line values: --bound NAME=LOWER:UPPER, --set KEY=VALUE
// and --speeds. The first byte chooses the parser, the rest is the value as typed. Each
// either gives a result that keeps its promises or throws std::invalid_argument.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "frictune/data/measurements.h"
#include "frictune/data/synthetic.h"
#include "frictune/identify/bounds.h"
#include "frictune/sim/config.h"

namespace {

void Require(bool condition) {
  if (!condition) std::abort();
}

void Bound(const std::string& value) {
  frictune::Measurements data;
  data.speed = {-2.0, -0.1, 0.1, 2.0};
  data.torque = {-1.0, -0.5, 0.5, 1.0};
  frictune::StribeckBounds bounds = frictune::DefaultStribeckBounds(data);
  bounds.Apply(value);
  bounds.Validate();
  for (int i = 0; i < frictune::StribeckParameters::kSize; ++i) {
    Require(std::isfinite(bounds.lower[i]) && bounds.lower[i] < bounds.upper[i]);
  }
}

void Set(const std::string& value) {
  frictune::SimulationConfig config;
  frictune::ApplyConfigOverride(value, &config);
  frictune::ConfigToJson(config).dump();
}

void Speeds(const std::string& value) {
  const std::vector<double> speeds = frictune::ParseSpeedSweep(value);
  Require(!speeds.empty());
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    Require(std::isfinite(speeds[i]) && speeds[i] != 0.0);
    if (i > 0) Require(speeds[i - 1] <= speeds[i]);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string value(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 3) {
      case 0:
        Bound(value);
        break;
      case 1:
        Set(value);
        break;
      default:
        Speeds(value);
        break;
    }
  } catch (const std::invalid_argument&) {
    // A refused value: what the command line turns into exit 2.
  }
  return 0;
}
