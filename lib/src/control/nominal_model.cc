#include "frictune/control/nominal_model.h"

#include <algorithm>

#include "frictune/validation.h"

namespace frictune {

NominalModel::NominalModel(const Manipulator& model, double current_limit)
    : model_(model), current_limit_(current_limit) {
  RequireAbove("drive.current_limit", current_limit, 0.0);
}

double NominalModel::Current(double angle, double speed, double acceleration) const {
  return std::clamp(model_.CurrentFor(angle, speed, acceleration), -current_limit_,
                    current_limit_);
}

}  // namespace frictune
