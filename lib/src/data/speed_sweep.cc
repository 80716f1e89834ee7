#include "frictune/data/speed_sweep.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "frictune/data/parse_number.h"

namespace frictune {
namespace {

double ParseSpeed(const std::string& text, const std::string& specification) {
  double value = 0.0;
  if (ParseNumber(text, &value) != NumberParse::kOk) {
    throw std::invalid_argument("speeds '" + specification + "': '" + text +
                                "' is not a finite number");
  }
  return value;
}

}  // namespace

std::vector<double> ParseSpeedSweep(const std::string& specification) {
  std::vector<double> speeds;
  const bool log = specification.rfind("log:", 0) == 0;
  const bool lin = specification.rfind("lin:", 0) == 0;
  if (log || lin) {
    const auto parts = SplitText(specification.substr(4), ':');
    if (parts.size() != 3) {
      throw std::invalid_argument("speeds '" + specification +
                                  "' must be of the form log:MIN:MAX:N or lin:MIN:MAX:N");
    }
    const double low = ParseSpeed(parts[0], specification);
    const double high = ParseSpeed(parts[1], specification);
    const double count = ParseSpeed(parts[2], specification);
    if (!(low > 0.0 && high > low && count >= 2 && count == std::floor(count) &&
          count <= 1e6)) {
      throw std::invalid_argument("speeds '" + specification +
                                  "' needs 0 < MIN < MAX and a whole N in [2, 1e6]");
    }
    const int n = static_cast<int>(count);
    for (int i = 0; i < n; ++i) {
      const double fraction = static_cast<double>(i) / (n - 1);
      const double magnitude = log ? low * std::pow(high / low, fraction)
                                   : low + (high - low) * fraction;
      speeds.push_back(magnitude);
      speeds.push_back(-magnitude);
    }
  } else {
    for (const auto& part : SplitText(specification, ',')) {
      const double speed = ParseSpeed(part, specification);
      if (speed == 0.0) {
        throw std::invalid_argument("speeds '" + specification +
                                    "': zero speed has no steady friction; leave it out");
      }
      speeds.push_back(speed);
    }
    if (speeds.empty()) throw std::invalid_argument("speeds: the list is empty");
  }
  std::sort(speeds.begin(), speeds.end());
  return speeds;
}

}  // namespace frictune
