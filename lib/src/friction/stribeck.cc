#include "frictune/friction/stribeck.h"

namespace frictune {

StribeckParameters StribeckParameters::PaperTable2() {
  StribeckParameters p;
  p.values = {7.2401, 6.0127, 0.3660, 0.9460, 0.3102, 6.2149, 1.2681, 1.7982};
  return p;
}

std::vector<ParameterSpec> StribeckParameterSpecs(const DataScale& scale) {
  const double tau = scale.torque;
  std::vector<ParameterSpec> specs;
  for (const ParameterGroup group : {ParameterGroup::kPositive, ParameterGroup::kNegative}) {
    const bool positive = group == ParameterGroup::kPositive;
    const char* suffix = positive ? "_pos" : "_neg";
    const std::string branch = positive ? "positive branch" : "negative branch";
    ParameterSpec coulomb{std::string("Fc") + suffix, "N*m", "Coulomb torque, " + branch, group};
    coulomb.minimum = 0.0;
    coulomb.upper = 2.0 * tau;
    ParameterSpec breakaway{std::string("Fs") + suffix, "N*m",
                            "static (breakaway) torque, " + branch, group};
    breakaway.minimum = 0.0;
    breakaway.upper = 2.0 * tau;
    ParameterSpec speed{std::string("vs") + suffix, "rad/s", "Stribeck speed, " + branch, group,
                        SearchScale::kLog, false};
    speed.minimum = 0.0;
    speed.lower = scale.min_speed / 10.0;
    speed.upper = 2.0 * scale.max_speed;
    ParameterSpec viscous{std::string("sigma") + suffix, "N*m*s/rad",
                          "viscous coefficient, " + branch, group};
    viscous.upper = 2.0 * tau / scale.max_speed;
    specs.insert(specs.end(), {coulomb, breakaway, speed, viscous});
  }
  return specs;
}

}  // namespace frictune
