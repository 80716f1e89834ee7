#include "frictune/optimize/box_problem.h"

#include <algorithm>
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
  if (!log_scale.empty()) {
    if (log_scale.size() != lower.size()) {
      std::ostringstream message;
      message << "the problem gives the scale of " << log_scale.size()
              << " variables, but has " << lower.size();
      throw std::invalid_argument(message.str());
    }
    for (std::size_t i = 0; i < lower.size(); ++i) {
      if (log_scale[i] && !(lower[i] > 0.0)) {
        std::ostringstream message;
        message << "variable " << i << " is on a log scale, so its bounds must be > 0, while ["
                << lower[i] << ", " << upper[i] << "] was given";
        throw std::invalid_argument(message.str());
      }
    }
  }
  if (!cost) throw std::invalid_argument("the problem has no cost function");
  if (!block_cost && !block_costs) return;
  if (block_of.size() != lower.size()) {
    std::ostringstream message;
    message << "the problem groups " << block_of.size() << " variables into cost terms, but has "
            << lower.size();
    throw std::invalid_argument(message.str());
  }
  for (std::size_t j = 0; j < block_of.size(); ++j) {
    if (block_of[j] < 0) {
      std::ostringstream message;
      message << "variable " << j << " is in cost term " << block_of[j] << ", not one >= 0";
      throw std::invalid_argument(message.str());
    }
  }
  std::vector<bool> used(Blocks(), false);
  for (int block : block_of) used[block] = true;
  for (std::size_t b = 0; b < used.size(); ++b) {
    if (!used[b]) {
      std::ostringstream message;
      message << "cost term " << b << " has no variables";
      throw std::invalid_argument(message.str());
    }
  }
}

int BoxProblem::Blocks() const {
  if ((!block_cost && !block_costs) || block_of.empty()) return 1;
  return *std::max_element(block_of.begin(), block_of.end()) + 1;
}

std::vector<double> ToSearchCoordinates(std::vector<double> x, const std::vector<bool>& log_scale) {
  for (std::size_t j = 0; j < log_scale.size(); ++j) {
    if (log_scale[j]) x[j] = std::log(x[j]);
  }
  return x;
}

}  // namespace frictune
