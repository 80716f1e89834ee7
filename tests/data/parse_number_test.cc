#include "frictune/data/parse_number.h"

#include <gtest/gtest.h>

#include <limits>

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

// Against the range given and against what std::uint64_t holds: the ends are taken, one
// past either end is not, and anything but plain digits is not a whole number.
TEST(ParseWholeNumber, TakesDigitsWithinTheRangeOnly) {
  EXPECT_EQ(ParseWholeNumber("2", 2, 50), 2u);
  EXPECT_EQ(ParseWholeNumber("50", 2, 50), 50u);
  EXPECT_EQ(ParseWholeNumber("1", 2, 50), std::nullopt);
  EXPECT_EQ(ParseWholeNumber("51", 2, 50), std::nullopt);
  const std::uint64_t largest = std::numeric_limits<std::uint64_t>::max();
  EXPECT_EQ(ParseWholeNumber("18446744073709551615", 0, largest), largest);
  EXPECT_EQ(ParseWholeNumber("18446744073709551616", 0, largest), std::nullopt);
  for (const char* text : {"", "-1", "+1", "1.0", "1e3", " 1", "1 ", "0x10", "abc"}) {
    EXPECT_EQ(ParseWholeNumber(text, 0, largest), std::nullopt) << "'" << text << "'";
  }
}

TEST(SplitText, KeepsEmptyItemsButNoTrailingOne) {
  EXPECT_EQ(SplitText("a,b,,c", ','), (std::vector<std::string>{"a", "b", "", "c"}));
  EXPECT_EQ(SplitText("a,", ','), (std::vector<std::string>{"a"}));
  EXPECT_TRUE(SplitText("", ',').empty());
}

// JoinText undoes SplitText for items without the separator, and puts it only between.
TEST(JoinText, PutsTheSeparatorBetweenItemsOnly) {
  EXPECT_EQ(JoinText({}, ", "), "");
  EXPECT_EQ(JoinText({"ga"}, ", "), "ga");
  EXPECT_EQ(JoinText({"ga", "", "ceres"}, ", "), "ga, , ceres");
  const std::vector<std::string> items = {"ga", "ceres", "separable"};
  EXPECT_EQ(SplitText(JoinText(items, ","), ','), items);
}

}  // namespace
}  // namespace frictune
