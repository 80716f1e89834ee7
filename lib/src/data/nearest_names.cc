#include "frictune/data/nearest_names.h"

#include <algorithm>
#include <numeric>

namespace frictune {

std::size_t EditDistance(const std::string& a, const std::string& b) {
  // One row of the distance table: row[j] is the distance between the first i characters
  // of a and the first j of b.
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({above + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::vector<std::string> NearestNames(const std::string& typed,
                                      const std::vector<std::string>& names) {
  std::vector<std::string> nearest;
  if (typed.empty()) return nearest;
  for (const std::string& name : names) {
    if (typed.size() >= 3 && name.size() > typed.size() && name.rfind(typed, 0) == 0) {
      nearest.push_back(name);
    }
  }
  if (!nearest.empty()) return nearest;
  std::size_t best = typed.size() <= 4 ? 1 : 2;
  for (const std::string& name : names) {
    const std::size_t distance = EditDistance(typed, name);
    if (distance > best) continue;
    if (distance < best) nearest.clear();
    best = distance;
    nearest.push_back(name);
  }
  return nearest;
}

std::string DidYouMean(const std::string& typed, const std::vector<std::string>& names,
                       const std::string& prefix) {
  const std::vector<std::string> nearest = NearestNames(typed, names);
  if (nearest.empty() || nearest.size() > 3) return "";
  std::string text = "did you mean ";
  for (std::size_t i = 0; i < nearest.size(); ++i) {
    if (i > 0) text += i + 1 == nearest.size() ? " or " : ", ";
    text += prefix + nearest[i];
  }
  return text + "?";
}

std::string MisspeltColumn(const std::vector<std::string>& wanted,
                           const std::vector<std::string>& present) {
  for (const std::string& column : present) {
    const std::vector<std::string> nearest = NearestNames(column, wanted);
    if (!nearest.empty()) return "'" + column + "' may be '" + nearest.front() + "' misspelt";
  }
  return "";
}

}  // namespace frictune
