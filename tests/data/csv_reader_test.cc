#include "frictune/data/csv_reader.h"

#include <gtest/gtest.h>

#include <time.h>

#include <algorithm>

#include "test_support.h"

namespace frictune {
namespace {

Measurements Parse(const std::string& text, std::vector<std::string>* warnings = nullptr) {
  return ParseMeasurementsCsv(text, "run3.csv", Drive{}, warnings);
}

// The message of the DataError that parsing `text` throws.
std::string ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const DataError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(CsvReader, ReadsTorqueAndKeepsOtherColumnsAsSignals) {
  std::vector<std::string> warnings;
  const Measurements data =
      Parse("# a comment\n\nspeed,torque,temperature,humidity\n1.5,2.0,30,0.4\n-2,-3,31,0.5\n",
            &warnings);
  ASSERT_EQ(data.size(), 2u);
  EXPECT_DOUBLE_EQ(data.speed[1], -2.0);
  EXPECT_DOUBLE_EQ(data.torque[1], -3.0);
  EXPECT_EQ(data.line[0], 4);
  EXPECT_DOUBLE_EQ(data.signals.at("temperature")[1], 31.0);
  EXPECT_DOUBLE_EQ(data.signals.at("humidity")[0], 0.4);
  EXPECT_TRUE(warnings.empty());
}

TEST(CsvReader, ConvertsCurrentThroughTheDrive) {
  // Paper defaults: 630 * 0.9 * 0.035 = 19.845 N*m per ampere.
  const Measurements data = Parse("speed,current\n1,0.5\n");
  EXPECT_NEAR(data.torque[0], 0.5 * 19.845, 1e-12);
  Drive drive;
  drive.gear_ratio = 100.0;
  drive.efficiency = 0.5;
  drive.torque_constant = 0.1;
  const Measurements custom = ParseMeasurementsCsv("speed,current\n1,2\n", "x.csv", drive, nullptr);
  EXPECT_NEAR(custom.torque[0], 10.0, 1e-12);
}

TEST(CsvReader, PrefersTorqueWhenBothArePresentAndSaysSo) {
  std::vector<std::string> warnings;
  const Measurements data = Parse("speed,current,torque\n1,100,2\n", &warnings);
  EXPECT_DOUBLE_EQ(data.torque[0], 2.0);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("using 'torque'"), std::string::npos);
}

TEST(CsvReader, DropsZeroSpeedRowsWithAWarningNamingTheLines) {
  std::vector<std::string> warnings;
  const Measurements data = Parse("speed,torque\n0,1\n1,2\n0.0,3\n", &warnings);
  EXPECT_EQ(data.size(), 1u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("dropped 2 row(s) with zero speed"), std::string::npos);
  EXPECT_NE(warnings[0].find("line 2, 4"), std::string::npos);
}

TEST(CsvReader, AcceptsWindowsLineEndingsSpacesAndPlusSigns) {
  const Measurements data = Parse("speed , torque\r\n +1.0 , 2e-3\r\n");
  EXPECT_DOUBLE_EQ(data.speed[0], 1.0);
  EXPECT_DOUBLE_EQ(data.torque[0], 2e-3);
}

TEST(CsvReader, IgnoresAByteOrderMark) {
  const Measurements data = Parse("\xEF\xBB\xBFspeed,torque\n1,2\n");
  EXPECT_DOUBLE_EQ(data.torque[0], 2.0);
}

TEST(CsvReader, RejectsANonNumericCellWithLineAndColumn) {
  EXPECT_EQ(ErrorOf("speed,torque\n1,2\n3,abc\n"), "run3.csv:3:2: 'abc' is not a number");
  EXPECT_EQ(ErrorOf("speed,torque\n1,2x\n"), "run3.csv:2:2: '2x' is not a number");
}

TEST(CsvReader, RejectsNanAndInfinity) {
  EXPECT_EQ(ErrorOf("speed,torque\nnan,2\n"), "run3.csv:2:1: 'nan' is not a finite number");
  EXPECT_EQ(ErrorOf("speed,torque\n1,inf\n"), "run3.csv:2:2: 'inf' is not a finite number");
  EXPECT_EQ(ErrorOf("speed,torque\n1,1e999\n"),
            "run3.csv:2:2: '1e999' is out of the range of a double");
  // Finite, but its square times the rows would overflow J_e to infinity or NaN.
  EXPECT_EQ(ErrorOf("speed,torque\n1,2\n0.5,-1e200\n"),
            "run3.csv:3:2: '-1e200' is too large: frictune squares the values and sums the "
            "squares, so a value must lie within +-1e100 (rescale the column's unit)");
  EXPECT_EQ(ErrorOf("speed,torque\n1,1e100\n-1,2\n"), "(no error)");
}

TEST(CsvReader, RejectsAnEmptyCell) {
  EXPECT_EQ(ErrorOf("speed,torque\n1,\n"), "run3.csv:2:2: empty cell in column 'torque'");
}

// The column is the first field the header does not have, or the first one missing.
TEST(CsvReader, RejectsARaggedRowCountingItsFields) {
  EXPECT_EQ(ErrorOf("speed,torque\n1,2\n3,4,5\n"), "run3.csv:3:3: row has 3 fields, the header has 2");
  EXPECT_EQ(ErrorOf("speed,torque\n1\n"), "run3.csv:2:2: row has 1 fields, the header has 2");
}

TEST(CsvReader, ReadsEveryLineEnding) {
  for (const char* text : {"speed,torque\n1,2\n-3,-4\n", "speed,torque\r\n1,2\r\n-3,-4\r\n",
                           "speed,torque\r1,2\r-3,-4", "speed,torque\n1,2\r\n-3,-4"}) {
    const Measurements data = Parse(text);
    ASSERT_EQ(data.size(), 2u) << text;
    EXPECT_EQ(data.torque, (std::vector<double>{2.0, -4.0})) << text;
    EXPECT_EQ(data.line, (std::vector<int>{2, 3})) << text;
  }
}

TEST(CsvReader, ReadsQuotedCellsAndHeaders) {
  const Measurements data =
      Parse("\"speed\", \"torque\" ,\"note, with comma\"\n\"1.5\",2,\"3\"\n");
  EXPECT_EQ(data.speed, std::vector<double>{1.5});
  EXPECT_EQ(data.torque, std::vector<double>{2.0});
  EXPECT_EQ(data.signals.at("note, with comma"), std::vector<double>{3.0});
  EXPECT_EQ(ErrorOf("\"speed,torque\n1,2\n"),
            "run3.csv:1:1: unterminated quote (a quoted cell must end with '\"' on the same line)");
  EXPECT_EQ(ErrorOf("\"speed\"x,torque\n1,2\n"),
            "run3.csv:1:1: text 'x' after the closing quote of a cell");
}

TEST(CsvReader, IgnoresTrailingCommas) {
  const Measurements data = Parse("speed,torque,\n1,2,\n-3,-4\n-5,-6,,\n");
  EXPECT_EQ(data.torque, (std::vector<double>{2.0, -4.0, -6.0}));
  EXPECT_TRUE(data.signals.empty());
  // A trailing comma is not an empty value in a column the header names.
  EXPECT_EQ(ErrorOf("speed,torque\n1,\n"), "run3.csv:2:2: empty cell in column 'torque'");
}

// As European spreadsheets export: ';' between fields, ',' as the decimal mark.
TEST(CsvReader, ReadsSemicolonsWithDecimalCommasExactly) {
  const Measurements data = Parse("speed;torque;temperature\n0,5;1,25;20\n-2;-3,5;21,5\n");
  EXPECT_EQ(data.speed, (std::vector<double>{0.5, -2.0}));
  EXPECT_EQ(data.torque, (std::vector<double>{1.25, -3.5}));
  EXPECT_EQ(data.signals.at("temperature"), (std::vector<double>{20.0, 21.5}));
  const Measurements points = Parse("speed;torque\n0.5;1.25\n");
  EXPECT_EQ(points.torque, std::vector<double>{1.25});
}

// Where a number could be read two ways, the file is refused, never misread.
TEST(CsvReader, RefusesAmbiguousDecimalMarksSayingWhatToChange) {
  EXPECT_EQ(ErrorOf("speed;torque\n0,5;1,25\n1;1.5\n"),
            "run3.csv:3:2: '1.5' has a decimal '.' while line 2 column 1 has a decimal ',': use "
            "one decimal mark throughout the file");
  EXPECT_EQ(ErrorOf("speed;torque\n1.234,5;1\n"),
            "run3.csv:2:1: '1.234,5' has both ',' and '.'; thousands separators are not read: "
            "write the number without them (e.g. 1234,5)");
  EXPECT_EQ(ErrorOf("speed;torque\n1,2,3;1\n"), "run3.csv:2:1: '1,2,3' is not a number");
}

TEST(CsvReader, SaysWhenAFileLooksSemicolonSeparated) {
  const std::string message = ErrorOf("speed,torque\n0,5;1,25\n");
  EXPECT_EQ(message.rfind("run3.csv:2:3: row has 3 fields, the header has 2; the row holds ';', "
                          "so the file looks semicolon-separated",
                          0),
            0u)
      << message;
}

// Friction opposes motion; a sweep whose torque mostly has the other sign is refused
// rather than fitted as negative friction, and read with flip_sign.
TEST(CsvReader, RefusesTheOppositeSignConventionAndReadsItFlipped) {
  const std::string text = "speed,torque\n1,-2\n2,-3\n-1,2\n-2,3.5\n";
  EXPECT_EQ(ErrorOf(text),
            "run3.csv:2: 4 of 4 rows have a torque of the opposite sign to the speed, but "
            "friction opposes motion: the file looks recorded with the opposite sign "
            "convention; read it with the sign of the torque (or current) flipped (frictune: "
            "--flip-sign)");
  const Measurements flipped = ParseMeasurementsCsv(text, "run3.csv", Drive{}, nullptr, {true});
  EXPECT_EQ(flipped.torque, (std::vector<double>{2.0, 3.0, -2.0, -3.5}));
  // Flipping a file that was right is refused too.
  try {
    ParseMeasurementsCsv("speed,current\n1,2\n-1,-2\n", "run3.csv", Drive{}, nullptr, {true});
    FAIL() << "no error";
  } catch (const DataError& error) {
    EXPECT_NE(std::string(error.what()).find("without --flip-sign"), std::string::npos);
  }
  // A minority of rows against the speed (noise near zero torque) is data, not a convention.
  EXPECT_EQ(Parse("speed,torque\n1,-0.01\n2,3\n-1,-2\n").size(), 3u);
}

TEST(CsvReader, QuotesAHugeCellAsAShortExcerpt) {
  const std::string cell(10'000'000, 'x');
  const std::string message = ErrorOf("speed,torque\n1," + cell + "\n");
  EXPECT_LT(message.size(), 120u);
  EXPECT_EQ(message, "run3.csv:2:2: '" + std::string(40, 'x') +
                         "... (10000000 characters)' is not a number");
}

std::string ManyColumns(int count) {
  std::string header;
  for (int c = 0; c < count; ++c) header += (c ? ",c" : "c") + std::to_string(c);
  return header;
}

double ThreadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return now.tv_sec + 1e-9 * now.tv_nsec;
}

// The least CPU time of three reads of `text` [s]: CPU time, since on a busy machine the
// wall time of a longer read holds other processes' time slices.
double SecondsToRefuse(const std::string& text) {
  double best = 1e300;
  for (int i = 0; i < 3; ++i) {
    const double start = ThreadCpuSeconds();
    ErrorOf(text);
    best = std::min(best, ThreadCpuSeconds() - start);
  }
  return best;
}

// A pairwise duplicate check is quadratic in the columns: three times the columns must
// take about three times as long, not nine. Both sizes are far beyond the caches, which
// would otherwise favour the smaller one. The message lists a few names and the count.
TEST(CsvReader, AHeaderOfManyColumnsIsCheckedInLinearTime) {
  const std::string header = ManyColumns(200'000);
  const double small = SecondsToRefuse(header + "\n");
  const double large = SecondsToRefuse(ManyColumns(600'000) + "\n");
  EXPECT_LT(large / small, 6.0) << small << " s, " << large << " s";
  if (!testing::kSanitized) {
    EXPECT_LT(large, 5.0);
  }
  const std::string message = ErrorOf(header + "\n");
  EXPECT_NE(message.find("missing required column 'speed' (the header has: c0, c1, c2"),
            std::string::npos);
  EXPECT_NE(message.find("... (200000 columns in all))"), std::string::npos);
  EXPECT_LT(message.size(), 300u);
  EXPECT_EQ(ErrorOf(header + ",c199999\n"),
            "run3.csv:1:200001: duplicate column 'c199999' (also column 200000)");
}

TEST(CsvReader, RejectsAnEmptyFileAndAFileOfComments) {
  EXPECT_EQ(ErrorOf(""), "run3.csv: file is empty");
  EXPECT_EQ(ErrorOf("# only\n# comments\n\n"),
            "run3.csv: no header line (the file holds only comments)");
}

TEST(CsvReader, RejectsAFileWithoutHeader) {
  EXPECT_EQ(ErrorOf("1.0,2.0\n3,4\n"),
            "run3.csv:1:1: expected a header line naming the columns, found the number '1.0'");
}

TEST(CsvReader, RejectsAHeaderWithoutRows) {
  EXPECT_EQ(ErrorOf("speed,torque\n"), "run3.csv:1: header but no data rows");
}

TEST(CsvReader, RejectsMissingRequiredColumns) {
  EXPECT_EQ(ErrorOf("velocity,torque\n1,2\n"),
            "run3.csv:1: missing required column 'speed' (the header has: velocity, torque)");
  EXPECT_EQ(ErrorOf("speed,temperature\n1,2\n"),
            "run3.csv:1: missing required column: one of 'torque' or 'current' (the header "
            "has: speed, temperature)");
  // A column that looks like a slip for the one missing is pointed out.
  EXPECT_EQ(ErrorOf("sped,torque\n1,2\n"),
            "run3.csv:1: missing required column 'speed' (the header has: sped, torque; 'sped' "
            "may be 'speed' misspelt)");
  EXPECT_EQ(ErrorOf("speed,curent\n1,2\n"),
            "run3.csv:1: missing required column: one of 'torque' or 'current' (the header "
            "has: speed, curent; 'curent' may be 'current' misspelt)");
}

TEST(CsvReader, RejectsADuplicateColumn) {
  EXPECT_EQ(ErrorOf("speed,torque,speed\n1,2,3\n"),
            "run3.csv:1:3: duplicate column 'speed' (also column 1)");
}

TEST(CsvReader, RejectsAFileWhoseRowsAllHaveZeroSpeed) {
  EXPECT_EQ(ErrorOf("speed,torque\n0,1\n"), "run3.csv: no rows with non-zero speed");
}

TEST(CsvReader, RejectsAMissingFile) {
  try {
    ReadMeasurementsCsv("/nonexistent/run.csv", Drive{}, nullptr);
    FAIL() << "no error";
  } catch (const DataError& error) {
    EXPECT_EQ(std::string(error.what()),
              "/nonexistent/run.csv: cannot open file (No such file or directory)");
  }
}

TEST(CsvReader, RejectsAnInvalidDrive) {
  Drive drive;
  drive.efficiency = 1.5;
  EXPECT_THROW(ParseMeasurementsCsv("speed,current\n1,1\n", "x.csv", drive, nullptr),
               std::invalid_argument);
}

TEST(CsvReader, ReadsTheMeasuredSweeps) {
  for (const char* name : {"rvimlab_tro2021_drive1_steady_state.csv",
                           "rvimlab_tro2021_drive2_steady_state.csv",
                           "rvimlab_tro2021_drive3_steady_state.csv"}) {
    const Measurements data =
        ReadMeasurementsCsv(testing::SourcePath(std::string("data/measured/") + name), Drive{},
                            nullptr);
    EXPECT_GE(data.size(), 30u) << name;
    EXPECT_GT(data.CountPositive(), 10u) << name;
    EXPECT_GT(data.CountNegative(), 10u) << name;
    EXPECT_LT(data.MaxAbsTorque(), 0.01) << name;  // motor side, a few mN*m
  }
}

TEST(CsvReader, FormatRoundTripsExactly) {
  Measurements data;
  data.speed = {-0.1, 0.3};
  data.torque = {-1.0 / 3.0, 2.0 / 7.0};
  data.signals["temperature"] = {20.5, 21.25};
  const std::string text = FormatMeasurementsCsv(data, {"made by a test"});
  const Measurements back = Parse(text);
  EXPECT_EQ(back.speed, data.speed);
  EXPECT_EQ(back.torque, data.torque);
  EXPECT_EQ(back.signals.at("temperature"), data.signals.at("temperature"));
}

}  // namespace
}  // namespace frictune
