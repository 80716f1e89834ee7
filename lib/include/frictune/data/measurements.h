#pragma once

#include <map>
#include <string>
#include <vector>

namespace frictune {

// Friction measurements: one row per sample, every signal in SI units.
// `speed` [rad/s] and `torque` [N*m] are always present; the optional columns of the
// CSV contract (time, position, acceleration, temperature, load) and any other numeric
// column are kept by name in `signals`, in row order.
struct Measurements {
  std::string source;           // where the rows came from, for messages
  std::vector<double> speed;    // joint speed [rad/s], never zero
  std::vector<double> torque;   // friction torque [N*m]
  std::vector<int> line;        // line of each row in `source` (1-based), 0 if synthetic
  std::map<std::string, std::vector<double>> signals;

  std::size_t size() const { return speed.size(); }
  std::size_t CountPositive() const;
  std::size_t CountNegative() const;
  // Largest |torque| and the smallest and largest |speed|; used to scale default bounds.
  double MaxAbsTorque() const;
  // Mean |torque| [N*m], the scale an RMS residual is judged against; 0 without rows.
  double MeanAbsTorque() const;
  double MinAbsSpeed() const;
  double MaxAbsSpeed() const;
};

}  // namespace frictune
