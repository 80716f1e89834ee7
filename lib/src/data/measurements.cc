#include "frictune/data/measurements.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace frictune {

std::size_t Measurements::CountPositive() const {
  return std::count_if(speed.begin(), speed.end(), [](double v) { return v > 0.0; });
}

std::size_t Measurements::CountNegative() const {
  return std::count_if(speed.begin(), speed.end(), [](double v) { return v < 0.0; });
}

double Measurements::MaxAbsTorque() const {
  double largest = 0.0;
  for (double t : torque) largest = std::max(largest, std::abs(t));
  return largest;
}

double Measurements::MeanAbsTorque() const {
  if (torque.empty()) return 0.0;
  double sum = 0.0;
  for (double t : torque) sum += std::abs(t);
  return sum / static_cast<double>(torque.size());
}

double Measurements::MinAbsSpeed() const {
  double smallest = std::numeric_limits<double>::infinity();
  for (double v : speed) smallest = std::min(smallest, std::abs(v));
  return smallest;
}

double Measurements::MaxAbsSpeed() const {
  double largest = 0.0;
  for (double v : speed) largest = std::max(largest, std::abs(v));
  return largest;
}

}  // namespace frictune
