#pragma once

#include <string>

namespace frictune::testing {

// A file of the source tree, e.g. SourcePath("data/example_sweep.csv").
inline std::string SourcePath(const std::string& relative) {
  return std::string(FRICTUNE_SOURCE_DIR) + "/" + relative;
}

// The benchmark sweep of the paper's Table 2 (100 samples, noise sd 0.02 N*m), kept in
// data/ with its known optimum.
inline std::string Table2SweepPath() { return SourcePath("data/table2_n100.csv"); }

// True in the AddressSanitizer + UndefinedBehaviorSanitizer build, where numerical code
// runs a hundred times slower. Statistical tests of full-length optimiser runs skip there:
// the optimised build runs them, and shorter runs of the same code cover memory safety.
constexpr bool kSanitized =
#ifdef FRICTUNE_SANITIZED
    true;
#else
    false;
#endif

}  // namespace frictune::testing
