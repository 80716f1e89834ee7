#include "frictune/friction/friction_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "frictune/identify/model_data.h"
#include "frictune/identify/model_derivatives.h"
#include "frictune/identify/objective.h"

namespace frictune {
namespace {

// Every effect of the library alone (with its options set where the model needs them), and
// the base model: the models each check below runs on.
std::vector<FrictionModel> SingleEffectModels() {
  std::vector<FrictionModel> models = {FrictionModel()};
  for (const EffectInfo& info : EffectLibrary()) {
    Effect effect;
    effect.kind = info.kind;
    effect.reference_temperature = 40.0;
    if (info.kind == EffectKind::kPositionRipple) effect.harmonics = 3;
    models.push_back(FrictionModel({effect}));
  }
  return models;
}

// A time-ordered log with every signal, at random speeds of both signs (no zero speed):
// each model reads the signals it needs.
Measurements RandomLog(std::size_t rows, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Measurements data;
  data.source = "random";
  double time = 0.0, position = 0.0;
  for (std::size_t i = 0; i < rows; ++i) {
    // Log-uniform magnitudes from 0.01 to 5 rad/s cover the Stribeck region and beyond.
    const double magnitude = 0.01 * std::pow(500.0, unit(*rng));
    const double speed = unit(*rng) < 0.5 ? -magnitude : magnitude;
    time += 1e-3 + 1e-3 * unit(*rng);
    position += speed * 1e-3;
    data.speed.push_back(speed);
    data.torque.push_back(10.0 * (unit(*rng) - 0.5));
    data.line.push_back(0);
    data.signals["time"].push_back(time);
    data.signals["position"].push_back(position);
    data.signals["temperature"].push_back(20.0 + 40.0 * unit(*rng));
    data.signals["load"].push_back(10.0 * unit(*rng));
    data.signals["acceleration"].push_back(20.0 * (unit(*rng) - 0.5));
  }
  return data;
}

// A random point of the model's default box (log-uniform on a log scale).
std::vector<double> RandomPoint(const ParameterLayout& layout, std::mt19937_64* rng) {
  std::vector<double> p;
  for (const ParameterSpec& spec : layout.specs()) {
    const bool log = spec.scale == SearchScale::kLog;
    const double lo = log ? std::log(spec.lower) : spec.lower;
    const double hi = log ? std::log(spec.upper) : spec.upper;
    const double u = std::uniform_real_distribution<double>(lo, hi)(*rng);
    p.push_back(log ? std::exp(u) : u);
  }
  return p;
}

// The fast path (the vectorised branches of a static model; the block split of any model)
// is the template: to 1e-12 relative, the rounding of summing a few hundred squares in a
// different order, and far below any difference a wrong term would make. Each effect
// alone, and every static effect at once, so that each term also meets the others; a few
// rows at rest, where a static model is 0, count too.
TEST(FrictionModelTest, ObjectiveCostEqualsTemplateForBaseAndEveryEffect) {
  std::mt19937_64 rng(11);
  Measurements log = RandomLog(301, &rng);
  for (std::size_t i : {17, 150, 222}) log.speed[i] = 0.0;
  const DataScale scale = ScaleOf(log);
  std::vector<FrictionModel> models = SingleEffectModels();
  std::vector<Effect> statics;
  for (const FrictionModel& model : models) {
    if (!model.IsBase() && !model.IsDynamic()) statics.push_back(model.effects()[0]);
  }
  models.push_back(FrictionModel(statics));
  for (const FrictionModel& model : models) {
    SCOPED_TRACE(model.Description());
    const ModelObjective objective(model, PrepareModelData(log, model));
    const ParameterLayout layout = model.Layout(scale);
    for (int trial = 0; trial < 20; ++trial) {
      const std::vector<double> p = RandomPoint(layout, &rng);
      const double reference = objective.TemplateCost(p.data());
      ASSERT_GT(reference, 0.0);
      EXPECT_NEAR(objective.Cost(p.data()), reference, 1e-12 * reference);
      double blocks = 0.0;
      for (int b = 0; b < objective.Blocks(); ++b) blocks += objective.BlockCost(b, p.data());
      EXPECT_NEAR(blocks, reference, 1e-12 * reference);
      EXPECT_NEAR(objective.Rms(p.data()), std::sqrt(2.0 * reference / log.size()),
                  1e-12 * std::sqrt(reference));
    }
  }
}

// The base model splits into two blocks, one per branch, each the cost of its own rows.
TEST(FrictionModelTest, BaseModelBlocksAreTheBranchesCosts) {
  std::mt19937_64 rng(12);
  const Measurements log = RandomLog(200, &rng);
  const FrictionModel model;
  const ModelObjective objective(model, PrepareModelData(log, model));
  ASSERT_EQ(objective.Blocks(), 2);
  const std::vector<double> p = RandomPoint(model.Layout(ScaleOf(log)), &rng);
  double positive = 0.0, negative = 0.0;
  for (std::size_t i = 0; i < log.size(); ++i) {
    FrictionSample sample;
    sample.speed = log.speed[i];
    const double e = log.torque[i] - model.Torque(p.data(), sample);
    (log.speed[i] > 0.0 ? positive : negative) += 0.5 * e * e;
  }
  EXPECT_NEAR(objective.BlockCost(0, p.data()), positive, 1e-12 * positive);
  EXPECT_NEAR(objective.BlockCost(1, p.data()), negative, 1e-12 * negative);
}

// The base model's Torque is eq. (25) with the sign convention of docs/ARCHITECTURE.md, written out
// here from the paper, not from the library: T = sgn(v) [Fc + (Fs - Fc) e^{-(v/vs)^2}] +
// sigma v, each branch with its own four parameters of eq. (27).
TEST(FrictionModelTest, BaseTorqueIsEquation25) {
  const double x[8] = {7.2401, 6.0127, 0.3660, 0.9460, 0.3102, 6.2149, 1.2681, 1.7982};
  const FrictionModel model;
  for (double v : {-5.0, -1.3, -0.2, -0.01, 0.004, 0.1, 0.37, 2.0, 5.0}) {
    const double* b = v > 0.0 ? x : x + 4;
    const double sgn = v > 0.0 ? 1.0 : -1.0;
    const double expected =
        sgn * (b[0] + (b[1] - b[0]) * std::exp(-(v / b[2]) * (v / b[2]))) + b[3] * v;
    FrictionSample sample;
    sample.speed = v;
    EXPECT_NEAR(model.Torque(x, sample), expected, 1e-13 * std::abs(expected)) << "v = " << v;
  }
  FrictionSample rest;
  EXPECT_EQ(model.Torque(x, rest), 0.0);
}

// Each effect's term, written out from its equation in docs/effects.md, on top of eq. (25).
TEST(FrictionModelTest, EveryEffectAddsItsDocumentedTerm) {
  const double base[8] = {2.0, 3.0, 0.3, 0.5, 1.5, 2.5, 0.2, 0.7};
  FrictionSample s;
  s.speed = -0.4;
  s.position = 0.8;
  s.temperature = 50.0;
  s.load = 4.0;
  s.acceleration = 3.0;
  const double v = s.speed, av = std::abs(v);
  const double* n = base + 4;  // the negative branch
  const auto stribeck = [&](double fc, double fs, double vs, double delta, double sigma) {
    return -(fc + (fs - fc) * std::exp(-std::pow(av / vs, delta))) + sigma * v;
  };
  const auto torque = [&](const std::string& spec, std::vector<double> extra) {
    const FrictionModel model(ParseEffectList(spec));
    std::vector<double> p(base, base + 8);
    p.insert(p.end(), extra.begin(), extra.end());
    return model.Torque(p.data(), s);
  };
  EXPECT_NEAR(torque("stribeck-exponent", {1.1, 0.7}), stribeck(n[0], n[1], n[2], 0.7, n[3]), 1e-13);
  EXPECT_NEAR(torque("quadratic-viscous", {0.2, 0.3}),
              stribeck(n[0], n[1], n[2], 2.0, n[3]) + 0.3 * v * av, 1e-13);
  const double phase = 2.0 * M_PI * s.position / 0.25;
  EXPECT_NEAR(torque("position-ripple:harmonics=2", {0.25, 0.1, 0.2, 0.03, 0.04}),
              stribeck(n[0], n[1], n[2], 2.0, n[3]) + 0.1 * std::sin(phase) +
                  0.2 * std::cos(phase) + 0.03 * std::sin(2 * phase) + 0.04 * std::cos(2 * phase),
              1e-13);
  EXPECT_NEAR(torque("temperature:reference=30", {-0.01, -0.005}),
              stribeck(n[0] - 0.01 * 20.0, n[1], n[2], 2.0, n[3] - 0.005 * 20.0), 1e-13);
  EXPECT_NEAR(torque("load-dependent", {0.05, 0.08}),
              stribeck(n[0] + 0.05 * 4.0, n[1] + 0.08 * 4.0, n[2], 2.0, n[3]), 1e-13);
  EXPECT_NEAR(torque("inertia", {0.02}), stribeck(n[0], n[1], n[2], 2.0, n[3]) + 0.02 * 3.0, 1e-13);
  // LuGre at steady state (no state carried): z = sgn(v) g / sigma0, dz/dt = 0, so the
  // torque is eq. (25) whatever the bristles' stiffness and damping.
  EXPECT_NEAR(torque("lugre", {5000.0, 3.0}), stribeck(n[0], n[1], n[2], 2.0, n[3]), 1e-12);
}

// LuGre along a log: after a reversal the deflection z relaxes towards its new steady value
// with the exact exponential of dz/dt = v - sigma0 |v| z / g at constant v; the torque is
// sigma0 z + sigma1 dz/dt + sigma v. Checked against that closed form step by step.
TEST(FrictionModelTest, LugreFollowsTheBristleSolution) {
  const FrictionModel model(ParseEffectList("lugre"));
  const double p[10] = {2.0, 3.0, 0.3, 0.5, 1.5, 2.5, 0.2, 0.7, 2000.0, 1.5};
  FrictionState<double> state;
  FrictionSample s;
  s.speed = 0.5;
  s.time = 0.0;
  model.Torque(p, s, &state);
  const auto g = [&](double v) {
    const double* b = v > 0.0 ? p : p + 4;
    return b[0] + (b[1] - b[0]) * std::exp(-(v / b[2]) * (v / b[2]));
  };
  double z = g(0.5) / 2000.0;
  const double h = 2e-4;
  for (int k = 1; k <= 10; ++k) {
    s.speed = -0.05;
    s.time = k * h;
    const double steady = -g(s.speed) / 2000.0;
    z = steady + (z - steady) * std::exp(-2000.0 * 0.05 * h / g(s.speed));
    const double rate = s.speed - 2000.0 * 0.05 * z / g(s.speed);
    const double expected = 2000.0 * z + 1.5 * rate + p[7] * s.speed;
    EXPECT_NEAR(model.Torque(p, s, &state), expected, 1e-10) << "step " << k;
    EXPECT_NEAR(state.z, z, 1e-15);
  }
}

// Derivatives by Ceres jets through Torque (ModelDerivatives) equal central finite
// differences of the double-valued residuals, for every effect, LuGre's state included.
// LuGre's bristles are stiff (exp(-sigma0 |v| h / g) curves sharply), so a plain central
// difference is not accurate enough; Richardson's extrapolation of steps 1e-5 and 5e-6
// relative leaves truncation O(h^4) and rounding near 1e-11 of the derivative's scale,
// so 1e-6 of that scale is safe and still catches a wrong term.
TEST(FrictionModelTest, JetDerivativesEqualFiniteDifferencesForEveryEffect) {
  std::mt19937_64 rng(13);
  const Measurements log = RandomLog(120, &rng);
  const DataScale scale = ScaleOf(log);
  for (const FrictionModel& model : SingleEffectModels()) {
    SCOPED_TRACE(model.Description());
    const ModelData data = PrepareModelData(log, model);
    const ModelDerivatives derivatives(model, data);
    const ParameterLayout layout = model.Layout(scale);
    for (int trial = 0; trial < 3; ++trial) {
      std::vector<double> p = RandomPoint(layout, &rng);
      if (layout.Has("ripple_period")) {
        // The box holds the period the random torque happens to show, which may be tiny;
        // a few hundredths of a radian keeps x / P near 1 to 10 along this log, where a
        // finite difference resolves the phase's derivative.
        p[layout.IndexOf("ripple_period")] = std::uniform_real_distribution<double>(0.02, 0.1)(rng);
      }
      const Eigen::MatrixXd jacobian = derivatives.ResidualJacobian(p.data());
      ASSERT_EQ(jacobian.rows(), static_cast<Eigen::Index>(log.size()));
      ASSERT_EQ(jacobian.cols(), layout.size());
      for (int j = 0; j < layout.size(); ++j) {
        const double h = 1e-5 * std::max(std::abs(p[j]), 1e-3);
        const auto central = [&](double step) {
          std::vector<double> up = p, down = p;
          up[j] += step;
          down[j] -= step;
          const std::vector<double> r_up = ModelResiduals(model, up, data);
          const std::vector<double> r_down = ModelResiduals(model, down, data);
          std::vector<double> slope(r_up.size());
          for (std::size_t i = 0; i < slope.size(); ++i) slope[i] = (r_up[i] - r_down[i]) / (2 * step);
          return slope;
        };
        const std::vector<double> coarse = central(h), fine = central(0.5 * h);
        // A column that is all but zero (an exponential underflowing) is judged against
        // the rounding of the residuals, 4 eps |e| per difference of step h.
        double rounding = 0.0;
        for (double e : ModelResiduals(model, p, data)) {
          rounding = std::max(rounding, 8.0 * 2.2e-16 * std::abs(e) / h);
        }
        double scale_j = 0.0;
        for (std::size_t i = 0; i < log.size(); ++i) {
          scale_j = std::max(scale_j, std::abs(jacobian(i, j)));
        }
        for (std::size_t i = 0; i < log.size(); ++i) {
          // Richardson's extrapolation of two central differences: truncation O(h^4).
          const double numeric = (4.0 * fine[i] - coarse[i]) / 3.0;
          ASSERT_NEAR(jacobian(i, j), numeric, 1e-6 * scale_j + rounding)
              << layout[j].name << " at row " << i;
        }
      }
    }
  }
}

// The canonical order: a model keeps its effects in EffectKind order, whatever order they
// are named in, so the same names give the same model, parameters and torque.
TEST(FrictionModelTest, OrderOfNamingDoesNotChangeTheModel) {
  const FrictionModel a(ParseEffectList("position-ripple,quadratic-viscous,stribeck-exponent"));
  const FrictionModel b(ParseEffectList("stribeck-exponent,position-ripple,quadratic-viscous"));
  EXPECT_TRUE(a == b);
  EXPECT_EQ(a.ParameterNames(), b.ParameterNames());
  EXPECT_EQ(a.EffectNames(), (std::vector<std::string>{"stribeck-exponent", "quadratic-viscous",
                                                       "position-ripple"}));
}

// A model's specification is what --add reads back: the same effects with the same options,
// to the last bit of a reference temperature taken from a data mean.
TEST(FrictionModelTest, TheSpecificationReadsBackAsTheSameEffect) {
  for (const double reference : {25.0, 25.123456789012345, 11111111111125.0, -40.5}) {
    Effect temperature;
    temperature.kind = EffectKind::kTemperature;
    temperature.reference_temperature = reference;
    const Effect again = ParseEffect(EffectSpecification(temperature));
    EXPECT_EQ(again.kind, EffectKind::kTemperature);
    EXPECT_EQ(again.reference_temperature, reference) << EffectSpecification(temperature);
  }
  EXPECT_EQ(EffectSpecification(ParseEffect("temperature:reference=25.3")),
            "temperature:reference=25.3");
  EXPECT_EQ(EffectSpecification(ParseEffect("position-ripple:harmonics=3")),
            "position-ripple:harmonics=3");
  EXPECT_EQ(EffectSpecification(ParseEffect("position-ripple:harmonics=2")), "position-ripple");
}

// An unknown effect is refused with the list, and a slip of a name with the one it may be.
TEST(FrictionModelTest, AnUnknownEffectIsNamedWithTheNearestOne) {
  const auto message = [](const std::string& specification) {
    try {
      ParseEffect(specification);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("no exception");
  };
  EXPECT_EQ(message("quadratic-viscus").rfind(
                "unknown effect 'quadratic-viscus' (did you mean quadratic-viscous? the effects: "
                "stribeck-exponent, ",
                0),
            0u)
      << message("quadratic-viscus");
  EXPECT_EQ(message("ripple").rfind("unknown effect 'ripple' (the effects: stribeck-exponent, ", 0),
            0u)
      << message("ripple");
}

TEST(FrictionModelTest, AReferenceAtOrBelowAbsoluteZeroIsRefused) {
  EXPECT_THROW(ParseEffect("temperature:reference=-300"), std::invalid_argument);
  EXPECT_THROW(ParseEffect("temperature:reference=-273.15"), std::invalid_argument);
  EXPECT_NO_THROW(ParseEffect("temperature:reference=-40"));
  // The message states the limit in degC.
  try {
    ParseEffect("temperature:reference=-300");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("above absolute zero (-273.15), while -300"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace frictune
