#include "frictune/data/parse_number.h"

#include <gtest/gtest.h>

namespace frictune {
namespace {

TEST(ParseNumber, ReadsWholeDecimalNumbers) {
  double value = 0.0;
  EXPECT_EQ(ParseNumber("-2.5e-3", &value), NumberParse::kOk);
  EXPECT_DOUBLE_EQ(value, -2.5e-3);
  EXPECT_EQ(ParseNumber("+7", &value), NumberParse::kOk);
  EXPECT_DOUBLE_EQ(value, 7.0);
}

TEST(ParseNumber, SaysWhatIsWrongAndLeavesTheValueAlone) {
  double value = 42.0;
  EXPECT_EQ(ParseNumber("", &value), NumberParse::kNotANumber);
  EXPECT_EQ(ParseNumber("+", &value), NumberParse::kNotANumber);
  EXPECT_EQ(ParseNumber("+-1", &value), NumberParse::kNotANumber);
  EXPECT_EQ(ParseNumber("1.5x", &value), NumberParse::kNotANumber);
  EXPECT_EQ(ParseNumber("abc", &value), NumberParse::kNotANumber);
  EXPECT_EQ(ParseNumber("1e999", &value), NumberParse::kOutOfRange);
  EXPECT_EQ(ParseNumber("nan", &value), NumberParse::kNotFinite);
  EXPECT_EQ(ParseNumber("-inf", &value), NumberParse::kNotFinite);
  EXPECT_DOUBLE_EQ(value, 42.0);
}

}  // namespace
}  // namespace frictune
