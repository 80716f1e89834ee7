// A program outside the frictune tree, built against the installed package.
#include <cstdio>

#include "frictune/friction/stribeck.h"
#include "frictune/identify/objective.h"

int main() {
  frictune::Measurements data;
  data.speed = {1.0, -1.0};
  // Torques 0.1 N*m above and 0.05 N*m below the Table 2 model, so by eq. (29)
  // J_e = 1/2 (0.1^2 + 0.05^2) = 0.00625.
  const frictune::StribeckParameters p = frictune::StribeckParameters::PaperTable2();
  data.torque = {frictune::StribeckTorque(p.data(), 1.0) + 0.1,
                 frictune::StribeckTorque(p.data(), -1.0) - 0.05};
  const double cost = frictune::StribeckObjective(data).Cost(p.data());
  std::printf("consumer: J_e = %.5f (expected 0.00625)\n", cost);
  return cost > 0.00624 && cost < 0.00626 ? 0 : 1;
}
