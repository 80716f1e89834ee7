// A program outside the frictune tree, built against the installed package.
#include <cstdio>

#include "frictune/friction/friction_model.h"
#include "frictune/identify/objective.h"

int main() {
  frictune::Measurements data;
  data.speed = {1.0, -1.0};
  // Torques 0.1 N*m above and 0.05 N*m below the Table 2 model, so by eq. (29)
  // J_e = 1/2 (0.1^2 + 0.05^2) = 0.00625.
  const frictune::FrictionModel model;
  const frictune::StribeckParameters p = frictune::StribeckParameters::PaperTable2();
  frictune::FrictionSample forward, backward;
  forward.speed = 1.0;
  backward.speed = -1.0;
  data.torque = {model.Torque(p.data(), forward) + 0.1, model.Torque(p.data(), backward) - 0.05};
  const frictune::ModelObjective objective(model, frictune::PrepareModelData(data, model));
  const double cost = objective.Cost(p.data());
  std::printf("consumer: J_e = %.5f (expected 0.00625)\n", cost);
  return cost > 0.00624 && cost < 0.00626 ? 0 : 1;
}
