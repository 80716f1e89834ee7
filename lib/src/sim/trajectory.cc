#include "frictune/sim/trajectory.h"

#include <array>
#include <cstdio>

namespace frictune {
namespace {

// The columns of the CSV and JSON forms, in order, by their names in both.
struct Column {
  const char* name;
  double TrajectorySample::*member;
};
constexpr std::array<Column, 12> kColumns = {{
    {"t", &TrajectorySample::time},
    {"x_d", &TrajectorySample::reference},
    {"x", &TrajectorySample::angle},
    {"e", &TrajectorySample::error},
    {"s", &TrajectorySample::sliding_variable},
    {"current", &TrajectorySample::current},
    {"u_hat", &TrajectorySample::uncertainty_estimate},
    {"motor_torque", &TrajectorySample::motor_torque},
    {"equilibrator_torque", &TrajectorySample::equilibrator_torque},
    {"gravity_torque", &TrajectorySample::gravity_torque},
    {"friction_torque", &TrajectorySample::friction_torque},
    {"disturbance_torque", &TrajectorySample::disturbance_torque},
}};

}  // namespace

std::string FormatTrajectoryCsv(const Trajectory& trajectory) {
  std::string csv;
  for (const Column& column : kColumns) csv += std::string(csv.empty() ? "" : ",") + column.name;
  csv += '\n';
  char cell[32];
  for (const TrajectorySample& p : trajectory) {
    for (std::size_t c = 0; c < kColumns.size(); ++c) {
      // Time on a fixed grid of microseconds; every other value to 9 significant digits.
      std::snprintf(cell, sizeof cell, c == 0 ? "%.6f" : ",%.9g", p.*kColumns[c].member);
      csv += cell;
    }
    csv += '\n';
  }
  return csv;
}

nlohmann::json TrajectoryToJson(const Trajectory& trajectory) {
  nlohmann::json json = nlohmann::json::object();
  for (const Column& column : kColumns) {
    std::vector<double> values;
    values.reserve(trajectory.size());
    for (const TrajectorySample& p : trajectory) values.push_back(p.*column.member);
    json[column.name] = values;
  }
  return json;
}

}  // namespace frictune
