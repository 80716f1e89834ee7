#include "report/headless_browser.h"

#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>

namespace frictune::testing {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

std::string Unescape(std::string text) {
  const std::array<std::pair<std::string, std::string>, 5> entities = {
      {{"&quot;", "\""}, {"&lt;", "<"}, {"&gt;", ">"}, {"&#39;", "'"}, {"&amp;", "&"}}};
  for (const auto& [entity, character] : entities) {
    for (std::size_t at = text.find(entity); at != std::string::npos;
         at = text.find(entity, at + character.size())) {
      text.replace(at, entity.size(), character);
    }
  }
  return text;
}

std::uint32_t BigEndian(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

int Paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

}  // namespace

std::string FindChromium() {
  if (const char* chosen = std::getenv("FRICTUNE_CHROMIUM"); chosen && *chosen) {
    return ::access(chosen, X_OK) == 0 ? chosen : "";
  }
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "");
  for (std::string folder; std::getline(folders, folder, ':');) {
    for (const char* name : {"chromium", "chromium-browser"}) {
      const std::filesystem::path candidate = std::filesystem::path(folder) / name;
      if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    }
  }
  return "";
}

BrowserRun OpenInBrowser(const std::string& html_path, const std::string& screenshot_path) {
  BrowserRun run;
  run.screenshot = screenshot_path;
  const std::string chromium = FindChromium();
  if (chromium.empty()) {
    run.failure =
        "headless Chromium not found (no chromium or chromium-browser on PATH, or "
        "FRICTUNE_CHROMIUM is not an executable): install Debian's chromium (scripts/setup "
        "does) or set FRICTUNE_CHROMIUM to a Chromium binary";
    return run;
  }
  char profile_template[] = "/tmp/frictune_chromium_XXXXXX";
  const char* profile = ::mkdtemp(profile_template);
  if (!profile) {
    run.failure = "cannot create a Chromium profile folder";
    return run;
  }
  const std::string log = std::string(profile) + "/stderr.txt";
  const std::string command =
      "'" + chromium + "' --headless --no-sandbox --disable-gpu --no-first-run "
      "--disable-extensions --disable-background-networking --disable-dev-shm-usage "
      "--hide-scrollbars --user-data-dir=" + profile + " --window-size=1200,1600 --enable-logging=stderr --v=0 "
      "--screenshot='" + screenshot_path + "' --dump-dom 'file://" +
      std::filesystem::absolute(html_path).string() + "' 2>'" + log + "'";
  std::string dom;
  FILE* pipe = ::popen(command.c_str(), "r");
  std::array<char, 65536> buffer;
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) {
    dom.append(buffer.data(), n);
  }
  const int status = ::pclose(pipe);
  std::stringstream messages(ReadFile(log));
  for (std::string line; std::getline(messages, line);) {
    if (line.find(":CONSOLE") != std::string::npos) run.console.push_back(line);
  }
  std::filesystem::remove_all(profile);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    run.failure = "Chromium failed (" + command + ")";
    return run;
  }
  const std::string open = "<pre id=\"frictune-status\">";
  const std::size_t begin = dom.find(open);
  const std::size_t end = dom.find("</pre>", begin);
  if (begin != std::string::npos && end != std::string::npos && end > begin + open.size()) {
    run.status = nlohmann::json::parse(Unescape(dom.substr(begin + open.size(), end - begin - open.size())));
  }
  return run;
}

ScreenshotInk MeasureScreenshot(const std::string& png_path) {
  const std::string file = ReadFile(png_path);
  const auto* bytes = reinterpret_cast<const unsigned char*>(file.data());
  if (file.size() < 33 || file.compare(1, 3, "PNG") != 0) {
    throw std::runtime_error(png_path + ": not a PNG file");
  }
  const std::uint32_t width = BigEndian(bytes + 16), height = BigEndian(bytes + 20);
  const int depth = bytes[24], colour_type = bytes[25], interlace = bytes[28];
  const int channels = colour_type == 6 ? 4 : colour_type == 2 ? 3 : 0;
  if (depth != 8 || channels == 0 || interlace != 0) {
    throw std::runtime_error(png_path + ": not an 8-bit RGB or RGBA PNG");
  }
  std::string compressed;
  for (std::size_t at = 8; at + 8 <= file.size();) {
    const std::uint32_t length = BigEndian(bytes + at);
    if (file.compare(at + 4, 4, "IDAT") == 0) compressed.append(file, at + 8, length);
    at += 12 + length;
  }
  const std::size_t stride = std::size_t{width} * channels;
  std::vector<unsigned char> raw((stride + 1) * height);
  uLongf raw_size = raw.size();
  if (::uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(compressed.data()),
                   compressed.size()) != Z_OK ||
      raw_size != raw.size()) {
    throw std::runtime_error(png_path + ": corrupt image data");
  }
  // Undo the per-row filters of the PNG specification (none, sub, up, average, Paeth).
  std::vector<unsigned char> pixels(stride * height), zero(stride, 0);
  for (std::uint32_t y = 0; y < height; ++y) {
    const unsigned char filter = raw[y * (stride + 1)];
    const unsigned char* in = &raw[y * (stride + 1) + 1];
    unsigned char* row = &pixels[y * stride];
    const unsigned char* up = y > 0 ? &pixels[(y - 1) * stride] : zero.data();
    for (std::size_t i = 0; i < stride; ++i) {
      const int left = i >= std::size_t(channels) ? row[i - channels] : 0;
      const int corner = i >= std::size_t(channels) ? up[i - channels] : 0;
      const int predictor = filter == 1   ? left
                            : filter == 2 ? up[i]
                            : filter == 3 ? (left + up[i]) / 2
                            : filter == 4 ? Paeth(left, up[i], corner)
                                          : 0;
      row[i] = static_cast<unsigned char>(in[i] + predictor);
    }
  }
  std::set<std::uint32_t> colours;
  std::size_t painted = 0;
  const auto rgb = [&](std::size_t p) {
    return (std::uint32_t{pixels[p]} << 16) | (std::uint32_t{pixels[p + 1]} << 8) | pixels[p + 2];
  };
  const std::uint32_t background = rgb(0);
  for (std::size_t p = 0; p < pixels.size(); p += channels) {
    const std::uint32_t colour = rgb(p);
    if (colour != background) ++painted;
    if (colours.size() < 100000) colours.insert(colour);
  }
  return {static_cast<double>(painted) / (std::size_t{width} * height),
          static_cast<int>(colours.size())};
}

}  // namespace frictune::testing
