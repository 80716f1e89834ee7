#pragma once

// The sine and cosine of many angles at once, for the position ripple's fast path
// (vectorised_branch.cc): Eigen has no vectorised sine for double, and a row's scalar
// sine and cosine cost ten times the rest of the base model's row.

#include <Eigen/Core>

namespace frictune::internal {

// sine[i] = sin(phase[i]) and cosine[i] = cos(phase[i]) for 0 <= i < n [rad], by SLEEF's
// vectorised sincos (error within 1 ulp) on the widest vectors the build targets
// (AVX-512, AVX or SSE2; off x86, the C library's sin and cos). A remainder narrower than
// a vector goes through one zero-padded vector.
void SinCos(const double* phase, Eigen::Index n, double* sine, double* cosine);

}  // namespace frictune::internal
