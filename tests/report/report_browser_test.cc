// Every kind of HTML report, made the way a user makes it, opened in headless Chromium:
// no console message or error, the expected charts drawn with data, a screenshot that is
// not blank, and a 30,000-row report small and quick to draw.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "apps/run_frictune.h"
#include "frictune/report/html_report.h"
#include "frictune/report/output_file.h"
#include "report/headless_browser.h"
#include "scratch_files.h"
#include "test_support.h"

namespace frictune {
namespace {

using testing::TempPath;
// Opens the page and checks what every report must show; returns the page's status.
nlohmann::json ExpectRendered(const std::string& html, std::size_t charts) {
  const std::string png = html + ".png";
  const testing::BrowserRun run = testing::OpenInBrowser(html, png);
  if (!run.failure.empty()) {
    ADD_FAILURE() << run.failure;
    return nullptr;
  }
  for (const std::string& message : run.console) ADD_FAILURE() << "console: " << message;
  if (run.status.is_null()) {
    ADD_FAILURE() << html << ": the page wrote no status (its script did not finish)";
    return nullptr;
  }
  EXPECT_TRUE(run.status.at("errors").empty()) << run.status.dump();
  EXPECT_EQ(run.status.at("charts").get<std::size_t>(), charts) << run.status.dump();
  for (std::size_t i = 0; i < run.status.at("series_with_data").size(); ++i) {
    EXPECT_GE(run.status["series_with_data"][i].get<int>(), 1) << "chart " << i;
    // A chart's canvas with only axes, grid and labels paints a few thousand pixels;
    // its data add more. 2,000 rules out an empty canvas.
    EXPECT_GT(run.status["painted_pixels"][i].get<int>(), 2000) << "chart " << i;
  }
  const testing::ScreenshotInk ink = testing::MeasureScreenshot(png);
  // Header, text and charts cover well over 2 % of the window; a blank or error page
  // covers less, in a handful of colours.
  EXPECT_GT(ink.painted_share, 0.02) << png;
  EXPECT_GT(ink.colours, 50) << png;
  return run.status;
}

TEST(ReportBrowser, MissingBrowserIsAFailureThatSaysWhatToInstall) {
  const char* saved = std::getenv("FRICTUNE_CHROMIUM");
  const std::string previous = saved ? saved : "";
  ::setenv("FRICTUNE_CHROMIUM", "/nonexistent/chromium", 1);
  const testing::BrowserRun run = testing::OpenInBrowser("x.html", "x.png");
  saved ? ::setenv("FRICTUNE_CHROMIUM", previous.c_str(), 1) : ::unsetenv("FRICTUNE_CHROMIUM");
  EXPECT_NE(run.failure.find("install Debian's chromium"), std::string::npos) << run.failure;
}

TEST(ReportBrowser, PageWhoseScriptFailsIsCaught) {
  // A diagnose result without the fields its page draws: the page must say so, not pass.
  nlohmann::json result = {{"kind", "diagnose"}, {"candidates", nlohmann::json::array()}};
  const std::string html = TempPath("broken.html");
  WriteFileAtomically(html, RenderHtmlReport({result}));
  const testing::BrowserRun run = testing::OpenInBrowser(html, html + ".png");
  ASSERT_TRUE(run.failure.empty()) << run.failure;
  ASSERT_FALSE(run.status.is_null());
  EXPECT_EQ(run.status.at("charts"), 0);
  EXPECT_FALSE(run.status.at("errors").empty());
}

TEST(ReportBrowser, IdentifyPageDrawsFitResidualAndConvergence) {
  const std::string html = TempPath("identify.html");
  const auto run = testing::Frictune("identify " + testing::SourcePath("data/example_sweep.csv") +
                                     " --generations 200 --quiet --report " + html);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ExpectRendered(html, 3);
}

TEST(ReportBrowser, ComparePageDrawsEveryMethod) {
  const std::string html = TempPath("compare.html");
  const auto run = testing::Frictune("compare " + testing::Table2SweepPath() +
                                     " --methods ga,separable,ceres --generations 100 --quiet"
                                     " --report " + html);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json status = ExpectRendered(html, 3);
  // Torque chart: measured plus two branch curves per method.
  if (!status.is_null()) {
    EXPECT_EQ(status["series_with_data"][0], 1 + 2 * 3);
  }
}

TEST(ReportBrowser, SimulatePagesOfOneRunAndOfTwoControllersOverlaid) {
  const std::string one = TempPath("simulate.html"), two = TempPath("controllers.html");
  const std::string anftsm = TempPath("anftsm.json"), smc = TempPath("smc.json");
  const std::string common = "simulate --duration 3 --load 1 ";
  ASSERT_EQ(testing::Frictune(common + "--controller anftsm --json " + anftsm + " --report " + one)
                .exit_code, 0);
  ASSERT_EQ(testing::Frictune(common + "--controller smc --json " + smc).exit_code, 0);
  const auto report = testing::Frictune("report " + anftsm + " " + smc + " -o " + two);
  ASSERT_EQ(report.exit_code, 0) << report.output;
  ExpectRendered(one, 4);
  const nlohmann::json status = ExpectRendered(two, 4);
  // Tracking: x_d and both runs; error, current and U-hat: both runs.
  if (!status.is_null()) {
    EXPECT_EQ(status["series_with_data"], nlohmann::json({3, 2, 2, 2}));
  }
}

// The diagnose and tune pages from results with the fields docs/report.md lists.
std::vector<double> Ramp(int n, double from, double to) {
  std::vector<double> values;
  for (int i = 0; i < n; ++i) values.push_back(from + (to - from) * i / (n - 1));
  return values;
}

TEST(ReportBrowser, DiagnosePageDrawsResidualPerSignalAndTheFitBeforeAndAfter) {
  const int n = 200;
  const std::vector<double> speed = Ramp(n, -3.0, 3.0), temperature = Ramp(n, 20.0, 60.0);
  std::vector<double> torque, base_model, best_model, base_residual, best_residual;
  for (int i = 0; i < n; ++i) {
    const double v = speed[i];
    const double sign = v > 0 ? 1.0 : -1.0;
    torque.push_back(sign * 5.0 + 1.0 * v + 0.2 * v * std::abs(v));
    base_model.push_back(sign * 5.0 + 1.3 * v);
    best_model.push_back(torque.back() + 0.01 * std::sin(i));
    base_residual.push_back(torque.back() - base_model.back());
    best_residual.push_back(torque.back() - best_model.back());
  }
  nlohmann::json result = {
      {"kind", "diagnose"},
      {"run", {{"command", "frictune diagnose sweep.csv"}, {"input", "sweep.csv"},
               {"version", "0.1.0"}, {"date", "2026-01-01T00:00:00Z"}}},
      {"measurements", {{"speed", speed}, {"torque", torque}, {"temperature", temperature},
                        {"mean_abs_torque", 6.0}}},
      {"base", {{"rms", 0.3}, {"model_torque", base_model}, {"residuals", base_residual}}},
      {"best", {{"effect", "quadratic-viscous"}, {"rms", 0.01}, {"model_torque", best_model},
                {"residuals", best_residual}}},
      {"candidates", {{{"effect", "quadratic-viscous"}, {"rms", 0.01}, {"held_out_rms", 0.011},
                       {"ic", -900.0}},
                      {{"effect", "temperature"}, {"rms", 0.29}, {"held_out_rms", 0.3},
                       {"ic", -200.0}}}},
      {"missing_effect", "quadratic-viscous"},
      {"remaining_structure", false},
      {"failing_bins", {{{"signal", "speed"}, {"from", 2.0}, {"to", 3.0}}}},
  };
  const std::string html = TempPath("diagnose.html");
  WriteFileAtomically(html, RenderHtmlReport({result}));
  // Residual against speed and against temperature, then the fit.
  ExpectRendered(html, 3);
}

TEST(ReportBrowser, TunePageDrawsTheObjectiveAndEachScenarioBeforeAndAfter) {
  const int n = 500;
  const std::vector<double> t = Ramp(n, 0.0, 5.0);
  std::vector<double> e_before, e_after, current;
  for (double time : t) {
    e_before.push_back(0.01 * std::exp(-time));
    e_after.push_back(0.01 * std::exp(-4.0 * time));
    current.push_back(std::sin(time));
  }
  const nlohmann::json metrics_before = {{"iae", 0.01}, {"convergence_time", 2.0}};
  const nlohmann::json metrics_after = {{"iae", 0.0025}, {"convergence_time", 0.6}};
  std::vector<double> history;
  for (int g = 0; g < 50; ++g) history.push_back(1.0 + 9.0 * std::exp(-0.1 * g));
  const nlohmann::json gains = {{"k", 1.0}, {"k1", 2.0}, {"k2", 3.0}, {"gamma", 0.5}, {"delta", 0.1}};
  nlohmann::json result = {
      {"kind", "tune"},
      {"run", {{"command", "frictune tune"}, {"version", "0.1.0"}, {"date", "2026-01-01T00:00:00Z"}}},
      {"optimizer", "ga"}, {"gains", gains}, {"gains_before", gains},
      {"objective_before", 10.0}, {"objective_after", 1.0},
      {"objective_history", history},
      {"scenarios", {{{"name", "1.5 kg"},
                      {"before", {{"metrics", metrics_before},
                                  {"trajectory", {{"t", t}, {"e", e_before}, {"current", current}}}}},
                      {"after", {{"metrics", metrics_after},
                                 {"trajectory", {{"t", t}, {"e", e_after}, {"current", current}}}}}}}},
  };
  const std::string html = TempPath("tune.html");
  WriteFileAtomically(html, RenderHtmlReport({result}));
  // The objective per generation, then error and current of the one scenario.
  ExpectRendered(html, 3);
}

// The tune page as a user makes it later, from a plain tune --json: the objective's
// history, then error and current of each of the nine default scenarios.
TEST(ReportBrowser, TunePageFromASavedTuneJson) {
  const std::string json = TempPath("saved_tune.json"), html = TempPath("saved_tune.html");
  const auto tune = testing::Frictune("tune --controller smc --duration 0.5 --budget 12 "
                                      "--population 6 --seed 4 --json " + json);
  ASSERT_EQ(tune.exit_code, 0) << tune.output;
  const auto report = testing::Frictune("report " + json + " -o " + html);
  ASSERT_EQ(report.exit_code, 0) << report.output;
  const nlohmann::json status = ExpectRendered(html, 1 + 2 * 9);
  // The history chart has one series, each scenario's charts a run before and after.
  if (!status.is_null()) {
    EXPECT_EQ(status["series_with_data"][1], 2);
  }
}

TEST(ReportBrowser, ThirtyThousandRowReportIsUnderTenMegabytesAndDrawsInUnderThreeSeconds) {
  const std::string csv = TempPath("log.csv"), html = TempPath("log.html");
  ASSERT_EQ(testing::Frictune("generate --preset paper-table2 --speeds log:0.02:5:15000 "
                              "--noise 0.02 -o " + csv).exit_code, 0);
  const auto run =
      testing::Frictune("identify " + csv + " --method separable --quiet --report " + html);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_LT(std::filesystem::file_size(html), 10u * 1000 * 1000);
  // From navigation start to the last chart drawn, parsing the page included. The page's
  // work is the same on every load and only the machine's other load varies, so on a busy
  // machine the fastest of up to three loads is judged.
  double fastest = std::numeric_limits<double>::infinity();
  for (int load = 0; load < 3 && fastest >= 3000.0; ++load) {
    const nlohmann::json status = ExpectRendered(html, 2);
    if (status.is_null()) break;
    fastest = std::min(fastest, status.at("draw_ms").get<double>());
  }
  EXPECT_LT(fastest, 3000.0);
}

}  // namespace
}  // namespace frictune
