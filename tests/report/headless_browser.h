#pragma once

// Opens an HTML report in headless Chromium and reports what it drew: the page's status
// (written by lib/src/report/html/report.js), the browser's console messages and a
// screenshot.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace frictune::testing {

struct BrowserRun {
  std::string failure;               // non-empty when the browser could not be run
  nlohmann::json status;             // #frictune-status; null when the page wrote none
  std::vector<std::string> console;  // every console message and uncaught error
  std::string screenshot;            // PNG file of the top of the page
};

// The Chromium to run: $FRICTUNE_CHROMIUM when set (empty when it is not executable),
// else chromium or chromium-browser on PATH; empty when there is none.
std::string FindChromium();

// Loads `html_path` in headless Chromium with a fresh profile (sandbox off, so it runs as
// root in CI; shared memory in /tmp, as a container's /dev/shm may be tiny), writes a
// 1200 x 1600 screenshot to `screenshot_path` and reads the DOM.
BrowserRun OpenInBrowser(const std::string& html_path, const std::string& screenshot_path);

// Share of the screenshot's pixels that differ from its top-left pixel (the page
// background), and how many distinct colours it has. Throws std::runtime_error for a file
// that is not an 8-bit RGB or RGBA PNG.
struct ScreenshotInk {
  double painted_share = 0.0;
  int colours = 0;
};
ScreenshotInk MeasureScreenshot(const std::string& png_path);

}  // namespace frictune::testing
