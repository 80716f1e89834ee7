#include "frictune/data/nearest_names.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace frictune {
namespace {

// The distance by its recursive definition, without the table: the last characters
// matched or substituted, or one of them deleted.
std::size_t RecursiveDistance(const std::string& a, const std::string& b) {
  if (a.empty()) return b.size();
  if (b.empty()) return a.size();
  const std::string a_head = a.substr(0, a.size() - 1), b_head = b.substr(0, b.size() - 1);
  return std::min({RecursiveDistance(a_head, b_head) + (a.back() != b.back()),
                   RecursiveDistance(a_head, b) + 1, RecursiveDistance(a, b_head) + 1});
}

TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3u);  // two substitutions, one insertion
  EXPECT_EQ(EditDistance("", "abc"), 3u);
  EXPECT_EQ(EditDistance("abc", ""), 3u);
  EXPECT_EQ(EditDistance("method", "method"), 0u);
  EXPECT_EQ(EditDistance("methd", "method"), 1u);
  EXPECT_EQ(EditDistance("ab", "ba"), 2u);  // a transposition is two edits
  // Every pair of words of up to five letters over {a, b, c}, drawn at random.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> length(0, 5), letter(0, 2);
  for (int trial = 0; trial < 300; ++trial) {
    std::string a(length(rng), 'a'), b(length(rng), 'a');
    for (char& c : a) c = static_cast<char>('a' + letter(rng));
    for (char& c : b) c = static_cast<char>('a' + letter(rng));
    ASSERT_EQ(EditDistance(a, b), RecursiveDistance(a, b)) << a << " " << b;
  }
}

TEST(NearestNames, SuggestsAPrefixedNameOrTheNearestWithinASlip) {
  const std::vector<std::string> options = {"method", "methods", "seed", "flip-sign", "folds"};
  EXPECT_EQ(NearestNames("methd", options), (std::vector<std::string>{"method"}));
  EXPECT_EQ(NearestNames("metod", options), (std::vector<std::string>{"method"}));
  EXPECT_EQ(NearestNames("seeds", options), (std::vector<std::string>{"seed"}));
  // A name the text begins, of three characters or more, before any distance.
  EXPECT_EQ(NearestNames("flip", options), (std::vector<std::string>{"flip-sign"}));
  EXPECT_EQ(NearestNames("met", options), (std::vector<std::string>{"method", "methods"}));
  EXPECT_TRUE(NearestNames("fl", options).empty());
  // Up to four characters allow one edit, a longer text two.
  EXPECT_TRUE(NearestNames("sxxd", options).empty());         // two edits from "seed"
  EXPECT_EQ(NearestNames("fxldx", options), (std::vector<std::string>{"folds"}));
  EXPECT_TRUE(NearestNames("mxthxdx", options).empty());     // three from "method"
  EXPECT_TRUE(NearestNames("", options).empty());
  // Equals keep the order given.
  EXPECT_EQ(NearestNames("kx", {"kp", "ki", "kd"}), (std::vector<std::string>{"kp", "ki", "kd"}));
}

TEST(DidYouMean, ListsTheNearestWithTheirPrefix) {
  const std::vector<std::string> options = {"method", "methods", "json"};
  EXPECT_EQ(DidYouMean("methd", options, "--"), "did you mean --method?");
  EXPECT_EQ(DidYouMean("meth", options, "--"), "did you mean --method or --methods?");
  EXPECT_EQ(DidYouMean("plant.payloda", {"plant.payload", "plant.mass"}),
            "did you mean plant.payload?");
  EXPECT_EQ(DidYouMean("zzz", options), "");
  // Three are listed, four are no suggestion.
  EXPECT_EQ(DidYouMean("kx", {"kp", "ki", "kd"}), "did you mean kp, ki or kd?");
  EXPECT_EQ(DidYouMean("kx", {"kp", "ki", "kd", "k1"}), "");
}

}  // namespace
}  // namespace frictune
