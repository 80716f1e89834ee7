#include "frictune/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "frictune/sim/rk4.h"
#include "frictune/validation.h"

namespace frictune {
namespace {

// RK4's stability interval on the negative real axis is about [-2.785, 0]; 2 leaves a
// margin for the friction's stiction slope, the stiffest part of the plant.
constexpr double kRk4StableStep = 2.0;

// The first quantity of a sample that is not finite, or nullptr.
const char* FirstNonFinite(const TrajectorySample& sample) {
  const std::pair<const char*, double> values[] = {
      {"angle", sample.angle},
      {"reference", sample.reference},
      {"controller current", sample.current},
      {"motor torque", sample.motor_torque},
      {"sliding variable", sample.sliding_variable},
      {"uncertainty estimate", sample.uncertainty_estimate},
      {"equilibrator torque", sample.equilibrator_torque},
      {"gravity torque", sample.gravity_torque},
      {"friction torque", sample.friction_torque},
      {"disturbance torque", sample.disturbance_torque},
  };
  for (const auto& [name, value] : values) {
    if (!std::isfinite(value)) return name;
  }
  return nullptr;
}

std::string DivergedMessage(double time, const std::string& why) {
  std::ostringstream message;
  message << "diverged at t = " << time << " s: " << why
          << " (the controller's gains or the step are too aggressive for this plant)";
  return message.str();
}

}  // namespace

SimulationDiverged::SimulationDiverged(double time, const std::string& what)
    : std::runtime_error(DivergedMessage(time, what)), time_(time) {}

Simulator::Simulator(const Manipulator& plant, const Disturbance& disturbance,
                     const ReferenceSettings& reference, const DigitalControlSettings& settings)
    : plant_(plant), disturbance_(disturbance), reference_(reference), settings_(settings) {
  RequireAbove("control.sample_time", settings.sample_time, 0.0);
  if (settings.substeps < 1) {
    throw std::invalid_argument("control.substeps must be >= 1, while " +
                                std::to_string(settings.substeps) + " was given");
  }
  RequireAbove("drive.current_limit", settings.current_limit, 0.0);
  reference.Validate();
  const double step = settings.sample_time / settings.substeps;
  const double stiffness = step * plant.friction().StictionSlope() / plant.Inertia();
  if (stiffness > kRk4StableStep) {
    std::ostringstream message;
    message << "control.substeps = " << settings.substeps << " at control.sample_time = "
            << settings.sample_time << " s gives an RK4 step of " << step
            << " s, too long for the friction's stiction slope (h * slope / J = " << stiffness
            << " > " << kRk4StableStep
            << "): raise control.substeps, shorten control.sample_time or widen "
               "friction.zero_speed_band";
    throw std::invalid_argument(message.str());
  }
}

Simulator::State Simulator::Derivative(double time, const State& state, double current,
                                       const FrictionState<double>* friction) const {
  return {state[1],
          plant_.Acceleration(state[0], state[1], current, disturbance_.Torque(time), friction)};
}

long Simulator::Periods(double duration, double sample_time) {
  RequireAbove("scenario.duration", duration, 0.0);
  return std::max(1L, std::lround(duration / sample_time));
}

void Simulator::Stream(Controller& controller, Encoder& encoder, const State& initial,
                       double duration, const SampleSink& sink) const {
  const double ts = settings_.sample_time;
  const long periods = Periods(duration, ts);
  const double h = ts / settings_.substeps;
  // LuGre's bristle state, held within each RK4 step and advanced after it.
  FrictionState<double> friction;
  plant_.friction().Advance(0.0, initial[0], initial[1], &friction);
  auto derivative = [this, &friction](double current) {
    return [this, current, &friction](double t, const State& x) {
      return Derivative(t, x, current, &friction);
    };
  };

  State state = initial;
  for (long k = 0; k <= periods; ++k) {
    const double t = k * ts;
    const ReferenceSample reference = reference_.At(t);
    const Encoder::Reading reading = encoder.Read(state[0], state[1]);
    ControllerInput input;
    input.angle = reading.angle;
    input.speed = reading.speed;
    input.reference_angle = reference.angle;
    input.reference_speed = reference.speed;
    input.reference_acceleration = reference.acceleration;
    const ControllerOutput command = controller.Update(input);
    const double current =
        std::clamp(command.current, -settings_.current_limit, settings_.current_limit);

    TrajectorySample sample;
    sample.time = t;
    sample.reference = reference.angle;
    sample.angle = state[0];
    sample.error = state[0] - reference.angle;
    sample.sliding_variable = command.sliding_variable;
    sample.current = current;
    sample.uncertainty_estimate = command.uncertainty_estimate;
    sample.motor_torque = plant_.TorquePerAmpere() * current;
    sample.equilibrator_torque = plant_.EquilibratorTorque(state[0]);
    sample.gravity_torque = plant_.GravityTorque(state[0]);
    sample.friction_torque = plant_.FrictionTorque(state[0], state[1], &friction);
    sample.disturbance_torque = disturbance_.Torque(t);
    if (const char* quantity = FirstNonFinite(sample)) {
      throw SimulationDiverged(t, std::string("the ") + quantity + " is not finite");
    }
    if (std::abs(sample.angle) > kDivergedAngle) {
      std::ostringstream why;
      why << "|angle| = " << std::abs(sample.angle) << " rad exceeds " << kDivergedAngle
          << " rad";
      throw SimulationDiverged(t, why.str());
    }
    if (!sink(sample) || k == periods) break;

    const auto f = derivative(current);
    for (int i = 0; i < settings_.substeps; ++i) {
      state = Rk4Step<2>(f, t + i * h, state, h);
      plant_.friction().Advance(t + (i + 1) * h, state[0], state[1], &friction);
    }
  }
}

}  // namespace frictune
