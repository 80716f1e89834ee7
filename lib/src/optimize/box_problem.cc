#include "frictune/optimize/box_problem.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace frictune {

void BoxProblem::Validate() const {
  if (lower.empty()) throw std::invalid_argument("the problem has no variables");
  if (lower.size() != upper.size()) {
    std::ostringstream message;
    message << "the problem has " << lower.size() << " lower bounds and " << upper.size()
            << " upper bounds";
    throw std::invalid_argument(message.str());
  }
  for (std::size_t i = 0; i < lower.size(); ++i) {
    if (!(std::isfinite(lower[i]) && std::isfinite(upper[i]) && lower[i] < upper[i])) {
      std::ostringstream message;
      message << "bounds of variable " << i << " must be finite with lower < upper, while ["
              << lower[i] << ", " << upper[i] << "] was given";
      throw std::invalid_argument(message.str());
    }
  }
  if (!cost) throw std::invalid_argument("the problem has no cost function");
}

}  // namespace frictune
