#include "frictune/fleet/content_hash.h"

#include <gtest/gtest.h>

namespace frictune {
namespace {

// Test vectors of the FNV-1a 64-bit hash from its published reference.
TEST(ContentHash, MatchesTheFnv1aReferenceVectors) {
  EXPECT_EQ(ContentHash(""), "cbf29ce484222325");
  EXPECT_EQ(ContentHash("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(ContentHash("foobar"), "85944171f73967e8");
}

TEST(ContentHash, TellsALogWithOneChangedDigitFromTheOriginal) {
  EXPECT_NE(ContentHash("speed,torque\n0.1,7.25\n"), ContentHash("speed,torque\n0.1,7.26\n"));
}

}  // namespace
}  // namespace frictune
