#pragma once

#include <string>
#include <vector>

#include "frictune/friction/data_scale.h"
#include "frictune/friction/friction_model.h"
#include "frictune/friction/parameter_layout.h"

namespace frictune {

// The search box of `model` scaled to the data's `scale` (identify/model_data.h ScaleOf;
// friction/stribeck.h and each effect's header give the rules), then narrowed or widened
// by "NAME=LOWER:UPPER" assignments (the --bound option). Throws std::invalid_argument for
// an unknown name, a bad number or a box that ParameterLayout::Validate rejects.
ParameterBounds DefaultBounds(const FrictionModel& model, const DataScale& scale,
                              const std::vector<std::string>& assignments = {});

// Applies "NAME=LOWER:UPPER" assignments to `bounds` in order, checking the box after
// each, since each sets both ends of one parameter. Throws std::invalid_argument: for an
// assignment that does not parse (an unknown name, a bad number), the layout's message;
// for a box it leaves invalid, "'ASSIGNMENT': " and the reason.
void ApplyBoundAssignments(const ParameterLayout& layout,
                           const std::vector<std::string>& assignments, ParameterBounds* bounds);

}  // namespace frictune
