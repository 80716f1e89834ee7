#include "frictune/plant/equilibrator.h"

#include <algorithm>
#include <cmath>

#include "frictune/validation.h"

namespace frictune {

Equilibrator::Equilibrator(const EquilibratorParameters& parameters) : parameters_(parameters) {
  RequireAbove("equilibrator.initial_pressure", parameters.initial_pressure, 0.0);
  RequireAbove("equilibrator.piston_area", parameters.piston_area, 0.0);
  RequireAbove("equilibrator.initial_gas_volume", parameters.initial_gas_volume, 0.0);
  RequireAtLeast("equilibrator.polytropic_index", parameters.polytropic_index, 1.0);
  RequireAtLeast("equilibrator.lever_arm", parameters.lever_arm, 0.0);
  RequireFinite("equilibrator.neutral_angle", parameters.neutral_angle);
  // Half the gas volume at the stop keeps the pressure ratio below 2^n.
  RequireInRange("equilibrator.stroke", parameters.stroke, 1e-9,
                 0.5 * parameters.initial_gas_volume / parameters.piston_area);
}

double Equilibrator::PistonDisplacement(double angle) const {
  const double free = parameters_.lever_arm * (angle - parameters_.neutral_angle);
  return std::clamp(free, -parameters_.stroke, parameters_.stroke);
}

double Equilibrator::Force(double angle) const {
  const auto& p = parameters_;
  const double volume = p.initial_gas_volume - PistonDisplacement(angle) * p.piston_area;
  return p.initial_pressure * p.piston_area * std::pow(p.initial_gas_volume / volume,
                                                       p.polytropic_index);
}

double Equilibrator::Torque(double angle) const { return parameters_.lever_arm * Force(angle); }

double Equilibrator::CompressionWork(double displacement) const {
  // Integral of p0 S (V0 / (V0 - S x))^n dx from 0 to the displacement; n = 1 is the log.
  const auto& p = parameters_;
  const double ratio = p.initial_gas_volume / (p.initial_gas_volume - p.piston_area * displacement);
  const double n = p.polytropic_index;
  const double scale = p.initial_pressure * p.initial_gas_volume;
  if (n == 1.0) return scale * std::log(ratio);
  return scale * (std::pow(ratio, n - 1.0) - 1.0) / (n - 1.0);
}

double Equilibrator::PotentialEnergy(double angle) const {
  const double displacement = PistonDisplacement(angle);
  const double free = parameters_.lever_arm * (angle - parameters_.neutral_angle);
  // Beyond a stop the force stays at its end value, so its work grows linearly.
  return CompressionWork(displacement) + Force(angle) * (free - displacement);
}

}  // namespace frictune
