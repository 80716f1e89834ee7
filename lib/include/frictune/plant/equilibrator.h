#pragma once

namespace frictune {

// The gas-spring equilibrator of the picking manipulator, paper eqs. (3)-(4) with the
// values of Table 1. The cylinder acts tangentially on a lever of length l, so the
// piston moves by the arc length of the lever: dL = l * (theta - neutral_angle), positive
// when the gas is compressed (theta is the arm's angle below horizontal, so lowering the
// arm compresses the spring). The piston is stopped mechanically at +-stroke; beyond the
// stops the force stays at its end value, which keeps V0 - dL*S > 0 whatever the angle.
struct EquilibratorParameters {
  double initial_pressure = 0.35e6;    // p0, accumulator pressure at dL = 0 [Pa], > 0 (Table 1)
  double piston_area = 6.8e-5;         // S [m^2], > 0 (Table 1)
  double initial_gas_volume = 7.654e-5;  // V0 [m^3], > 0 (Table 1)
  double polytropic_index = 1.2;       // n [-], >= 1 (Table 1)
  double lever_arm = 0.15;             // l, pivot to the cylinder's line of action [m], >= 0
  double neutral_angle = 0.0;          // angle where the gas volume is V0 [rad]
  double stroke = 0.05;                // piston travel either side of neutral [m], > 0,
                                       // stroke*S < V0
};

class Equilibrator {
 public:
  // Throws std::invalid_argument naming the first value out of range.
  explicit Equilibrator(const EquilibratorParameters& parameters);

  // Piston displacement dL(theta) [m], clamped to the stroke.
  double PistonDisplacement(double angle) const;
  // Cylinder force p0 S (V0 / (V0 - dL S))^n [N], eq. (3).
  double Force(double angle) const;
  // T_R = l * force [N*m], eq. (4); it acts against increasing theta.
  double Torque(double angle) const;
  // Energy stored in the gas relative to the neutral angle [J]; d/dtheta of it is T_R.
  double PotentialEnergy(double angle) const;

  const EquilibratorParameters& parameters() const { return parameters_; }

 private:
  // Work done on the gas compressing it from 0 to displacement x within the stroke [J].
  double CompressionWork(double displacement) const;

  EquilibratorParameters parameters_;
};

}  // namespace frictune
