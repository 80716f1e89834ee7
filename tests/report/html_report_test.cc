#include "frictune/report/html_report.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "frictune/report/run_info.h"

namespace frictune {
namespace {

nlohmann::json Result(const std::string& kind) {
  nlohmann::json result = {{"value", 1.0}};
  StampRun(kind, "frictune " + kind + " data.csv", "data.csv", &result);
  return result;
}

// The page's embedded results, as the browser reads them.
nlohmann::json EmbeddedResults(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"frictune-results\">";
  const std::size_t begin = page.find(open) + open.size();
  return nlohmann::json::parse(page.substr(begin, page.find("</script>", begin) - begin));
}

TEST(HtmlReport, EveryCommandWithSomethingToLookAtHasAPage) {
  EXPECT_EQ(ReportKinds(),
            std::vector<std::string>({"compare", "diagnose", "identify", "simulate", "tune"}));
}

TEST(HtmlReport, StampNamesTheKindTheCommandAndTheVersion) {
  const nlohmann::json result = Result("identify");
  EXPECT_EQ(result["kind"], "identify");
  EXPECT_EQ(result["run"]["command"], "frictune identify data.csv");
  EXPECT_EQ(result["run"]["input"], "data.csv");
  EXPECT_EQ(result["run"]["version"], FrictuneVersion());
  // 2026-12-15T06:20:13Z
  EXPECT_EQ(result["run"]["date"].get<std::string>().size(), 20u);
}

TEST(HtmlReport, PageIsSelfContained) {
  const std::string page = RenderHtmlReport({Result("identify")});
  // uPlot, its licence and the page script are inlined; nothing is fetched.
  EXPECT_NE(page.find("uPlot"), std::string::npos);
  EXPECT_NE(page.find("MIT License"), std::string::npos);
  EXPECT_NE(page.find("FrictuneReport.page(\"identify\""), std::string::npos);
  EXPECT_EQ(page.find(" src="), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
}

TEST(HtmlReport, TitleNamesTheKindAndTheInputEscaped) {
  EXPECT_NE(RenderHtmlReport({Result("identify")}).find("<title>frictune identify: data.csv</title>"),
            std::string::npos);
  nlohmann::json result = {{"value", 1.0}};
  StampRun("simulate", "frictune simulate", "", &result);
  EXPECT_NE(RenderHtmlReport({result}).find("<title>frictune simulate</title>"), std::string::npos);
  StampRun("identify", "frictune identify", "a<b>.csv", &result);
  EXPECT_NE(RenderHtmlReport({result}).find("<title>frictune identify: a&lt;b&gt;.csv</title>"),
            std::string::npos);
}

TEST(HtmlReport, DataCannotCloseItsScriptElement) {
  nlohmann::json result = Result("identify");
  result["note"] = "</script><script>alert(1)</script><!--";
  const std::string page = RenderHtmlReport({result});
  EXPECT_EQ(page.find("</script><script>alert"), std::string::npos);
  EXPECT_EQ(EmbeddedResults(page)[0]["note"], result["note"]);
}

TEST(HtmlReport, LongSeriesKeepSixDigitsAndEveryOtherNumberKeepsAll) {
  nlohmann::json result = Result("simulate");
  std::vector<double> series(101, 0.1234567890123), short_list(100, 0.1234567890123);
  result["series"] = series;
  result["short"] = short_list;
  result["scalar"] = 0.1234567890123;
  const nlohmann::json embedded = EmbeddedResults(RenderHtmlReport({result}))[0];
  EXPECT_EQ(embedded["series"][100].get<double>(), 0.123457);
  EXPECT_EQ(embedded["short"][99].get<double>(), 0.1234567890123);
  EXPECT_EQ(embedded["scalar"].get<double>(), 0.1234567890123);
}

TEST(HtmlReport, SeveralSimulateResultsShareAPageAndNothingElseDoes) {
  const std::string page = RenderHtmlReport({Result("simulate"), Result("simulate")});
  EXPECT_EQ(EmbeddedResults(page).size(), 2u);
  EXPECT_THROW(RenderHtmlReport({Result("identify"), Result("identify")}), std::invalid_argument);
  EXPECT_THROW(RenderHtmlReport({Result("simulate"), Result("identify")}), std::invalid_argument);
  EXPECT_THROW(RenderHtmlReport({}), std::invalid_argument);
}

TEST(HtmlReport, ResultWithoutAKnownKindIsRefusedByName) {
  try {
    RenderHtmlReport({Result("teleport")});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("'teleport'"), std::string::npos) << error.what();
  }
  EXPECT_THROW(RenderHtmlReport({nlohmann::json{{"params", {}}}}), std::invalid_argument);
}

}  // namespace
}  // namespace frictune
