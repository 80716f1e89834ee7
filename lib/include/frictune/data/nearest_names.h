#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace frictune {

// Levenshtein distance: the fewest insertions, deletions and substitutions of one
// character that turn `a` into `b`.
std::size_t EditDistance(const std::string& a, const std::string& b);

// The names among `names` that `typed` may be a slip for, for an error message: those
// that `typed` begins, when it has three characters or more ("flip" for "flip-sign"),
// else the nearest by edit distance within one edit of a name of up to four characters
// and two of a longer one ("methd" for "method"). In the order of `names`; none when
// nothing is that near.
std::vector<std::string> NearestNames(const std::string& typed,
                                      const std::vector<std::string>& names);

// "did you mean a?" or "did you mean a or b?" for the NearestNames of `typed`, each
// written with `prefix` before it ("--" for options); empty when none is near, or when
// more than three are (a prefix such as "LN_" of a score of NLopt's names is no slip).
std::string DidYouMean(const std::string& typed, const std::vector<std::string>& names,
                       const std::string& prefix = "");

// For a message about a missing column: "'sped' may be 'speed' misspelt" for the first
// of the columns `present` that may be a slip for one of `wanted` (NearestNames), else
// empty.
std::string MisspeltColumn(const std::vector<std::string>& wanted,
                           const std::vector<std::string>& present);

}  // namespace frictune
