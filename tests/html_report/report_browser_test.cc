// The reports in a real browser: headless Chromium (Debian's `chromium`,
// installed by scripts/setup.sh for the tests) loads a run's, a compare's and
// a sweep's report.html from file:// with the network switched off, and
// checks that nothing failed (no console error, no exception, no failed or
// outgoing request), that every image, plot and the video load, that every
// figure on the page equals the one in the directory's JSON, and that the
// player, stepped to impact 10, draws the puck where impacts.csv puts it.
// Skipped, saying why, when there is no chromium.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "analysis/sweep/sweep_files.h"
#include "cli/run_wiper.h"
#include "devtools_pipe.h"
#include "png_pixels.h"

namespace wiper::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const char* kSweep =
    "name: report-sweep\n"
    "base: base.yaml\n"
    "grid: {plant.theta_deg: [36, 40, 44], controller.parameters.amplitude_deg: [2, 7, 12]}\n"
    "derive: {omega_for_impact_distance_m: 0.7}\n"
    "map: {analytic: period-one}\n";

std::string source(const std::string& relative) { return std::string(WIPER_SOURCE_DIR) + "/" + relative; }

void run_or_throw(const std::string& arguments) {
  const CommandResult result = run_wiper(arguments);
  if (result.exit_code != 0)
    throw std::runtime_error("wiper " + arguments + " exited " + std::to_string(result.exit_code) + ": " + result.err);
}

json read_json(const fs::path& path) { return json::parse(read_text(path)); }

// The value at a dotted key path, numbers indexing arrays (as the page's data-key).
const json* lookup(const json& root, const std::string& path) {
  const json* node = &root;
  std::stringstream keys(path);
  for (std::string key; std::getline(keys, key, '.');) {
    if (node->is_array()) {
      const size_t index = std::stoul(key);
      if (index >= node->size()) return nullptr;
      node = &(*node)[index];
    } else if (node->is_object() && node->contains(key)) {
      node = &(*node)[key];
    } else {
      return nullptr;
    }
  }
  return node;
}

// The significant digits a figure is shown with ("0.4999" has 4, "20" 2).
int shown_digits(const std::string& text) {
  std::string mantissa = text.substr(0, text.find_first_of("eE"));
  std::string digits;
  for (const char c : mantissa)
    if (c >= '0' && c <= '9') digits += c;
  const size_t first = digits.find_first_not_of('0');
  return first == std::string::npos ? 1 : static_cast<int>(digits.size() - first);
}

std::string with_digits(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

// One directory of each kind, made once by the wiper program.
struct Directories {
  sweep::test::TempDir root{"report-browser"};
  fs::path run, compare, sweep;
  std::string error;
  Directories() {
    try {
      run = root.path() / "run";
      run_or_throw("run " + source("scenarios/wiper_period_one_physics.yaml") +
                   " --set stop.duration_s=12 --no-report --out " + run.string());
      run_or_throw("render " + run.string() + " --out " + (run / "video.mp4").string() + " --size 320x180 --quiet");
      run_or_throw("report " + run.string());
      compare = root.path() / "compare";
      run_or_throw("compare " + source("scenarios/compare_period_one_ideal.yaml") +
                   " --set stop.impacts=30 --out " + compare.string());
      root.write("base.yaml", sweep::test::kMapBase);
      const fs::path sweep_file = root.write("sweep.yaml", kSweep);
      sweep = root.path() / "sweep";
      run_or_throw("sweep " + sweep_file.string() + " --jobs 2 --out " + sweep.string());
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
};

class ReportInBrowser : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    chromium_ = find_chromium();
    if (chromium_.empty()) return;
    directories_ = std::make_unique<Directories>();
    profile_ = directories_->root.path() / "profile";
    fs::create_directories(profile_);
    browser_ = std::make_unique<DevtoolsPipe>(chromium_, profile_.string(),
                                              (directories_->root.path() / "chromium.log").string());
  }
  static void TearDownTestSuite() {
    browser_.reset();
    directories_.reset();
  }
  void SetUp() override {
    if (chromium_.empty())
      GTEST_SKIP() << "no chromium on PATH (nor $WIPER_CHROMIUM): the browser test needs Debian's chromium, "
                      "which scripts/setup.sh installs for the tests";
    ASSERT_TRUE(directories_->error.empty()) << directories_->error;
  }

  // Opens `page` in a new tab, offline, and waits for it (and its video) to
  // load. Returns the tab's session; `problems` gets every console error,
  // exception, failed request and request to anything but a file.
  std::string open(const fs::path& page, std::vector<std::string>& problems) {
    const json target = browser_->call("Target.createTarget", {{"url", "about:blank"}});
    const std::string session =
        browser_->call("Target.attachToTarget", {{"targetId", target["targetId"]}, {"flatten", true}})["sessionId"];
    for (const char* domain : {"Page.enable", "Runtime.enable", "Log.enable", "Network.enable"})
      browser_->call(domain, json::object(), session);
    browser_->call("Network.emulateNetworkConditions",
                   {{"offline", true}, {"latency", 0}, {"downloadThroughput", -1}, {"uploadThroughput", -1}}, session);
    browser_->call("Emulation.setDeviceMetricsOverride",
                   {{"width", 1280}, {"height", 1000}, {"deviceScaleFactor", 1}, {"mobile", false}}, session);
    const size_t first_event = browser_->events().size();
    browser_->call("Page.navigate", {{"url", "file://" + fs::absolute(page).string()}}, session);
    EXPECT_TRUE(browser_->wait_for_event("Page.loadEventFired", session, std::chrono::seconds(60))) << page;
    const json video = evaluate(session, R"((() => new Promise(resolve => {
        const v = document.querySelector('video');
        if (!v) return resolve('no video');
        if (v.readyState >= 1 && v.videoWidth > 0) return resolve('loaded ' + v.videoWidth + 'x' + v.videoHeight);
        v.addEventListener('loadedmetadata', () => resolve('loaded ' + v.videoWidth + 'x' + v.videoHeight));
        v.addEventListener('error', () => resolve('error ' + (v.error ? v.error.code : '?')));
        setTimeout(() => resolve('timeout, readyState ' + v.readyState), 20000);
      }))())",
                                    true);
    video_state_ = video.get<std::string>();
    // Whatever the page did while loading, the player's first frame included.
    evaluate(session, "new Promise(r => requestAnimationFrame(() => requestAnimationFrame(() => r(1))))", true);
    const auto& events = browser_->events();
    for (size_t i = first_event; i < events.size(); ++i) {
      const json& e = events[i];
      if (e.value("sessionId", "") != session) continue;
      const std::string method = e.value("method", "");
      const json& p = e["params"];
      if (method == "Runtime.exceptionThrown") problems.push_back("exception: " + p["exceptionDetails"].dump());
      if (method == "Runtime.consoleAPICalled" && (p["type"] == "error" || p["type"] == "assert"))
        problems.push_back("console " + p["type"].get<std::string>() + ": " + p["args"].dump());
      if (method == "Log.entryAdded" && p["entry"]["level"] == "error")
        problems.push_back("log: " + p["entry"].value("text", "") + " " + p["entry"].value("url", ""));
      // A media element cancels its own range requests once it has what it
      // wants (net::ERR_ABORTED, canceled): not a load that failed. Whether
      // the video loaded is checked on the element itself.
      const bool media_cancelled = p.value("canceled", false) && p.value("type", "") == "Media";
      if (method == "Network.loadingFailed" && !media_cancelled) problems.push_back("failed request: " + p.dump());
      if (method == "Network.requestWillBeSent") {
        const std::string url = p["request"]["url"];
        if (url.rfind("file://", 0) != 0 && url.rfind("data:", 0) != 0 && url.rfind("about:", 0) != 0)
          problems.push_back("request off the disk: " + url);
      }
    }
    return session;
  }

  json evaluate(const std::string& session, const std::string& expression, bool await_promise = false) {
    const json result = browser_->call(
        "Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}, {"awaitPromise", await_promise}},
        session, std::chrono::seconds(60));
    if (result.contains("exceptionDetails")) throw std::runtime_error("page script failed: " + result.dump());
    return result["result"].value("value", json());
  }

  // Every image of the page loaded, every inline plot laid out.
  void expect_images_load(const std::string& session, size_t plots) {
    const json images = evaluate(session, R"(JSON.stringify({
        images: Array.from(document.images).map(i => ({src: i.src, ok: i.complete && i.naturalWidth > 0})),
        svgs: Array.from(document.querySelectorAll('figure.plot svg, .sweep-map svg')).map(s => {
          const b = s.getBoundingClientRect(); return b.width > 50 && b.height > 50; })}))");
    const json parsed = json::parse(images.get<std::string>());
    for (const json& image : parsed["images"]) EXPECT_TRUE(image["ok"].get<bool>()) << image["src"];
    EXPECT_GE(parsed["svgs"].size(), plots);
    for (const json& laid_out : parsed["svgs"]) EXPECT_TRUE(laid_out.get<bool>());
  }

  // Every figure of the page that names its key equals the file's; returns how many.
  size_t expect_figures_equal(const std::string& session, const fs::path& file) {
    const json truth = read_json(file);
    const json cells = json::parse(evaluate(session, R"(JSON.stringify(Array.from(
        document.querySelectorAll('[data-key]')).map(e => ({key: e.dataset.key,
        value: e.dataset.value === undefined ? '' : e.dataset.value, text: e.textContent.trim()}))))")
                                       .get<std::string>());
    for (const json& cell : cells) {
      const std::string key = cell["key"], value = cell["value"], text = cell["text"];
      const json* expected = lookup(truth, key);
      if (!expected) {
        ADD_FAILURE() << file << " has no key " << key;
        continue;
      }
      if (value.empty()) {  // a text figure: the outcome, the reason
        EXPECT_EQ(text, expected->get<std::string>()) << key;
      } else if (value == "null") {
        EXPECT_TRUE(expected->is_null()) << key << ": the page says n/a, the file " << expected->dump();
        EXPECT_EQ(text, "n/a") << key;
      } else {
        if (!expected->is_number()) {
          ADD_FAILURE() << key << ": the page shows a number, the file " << expected->dump();
          continue;
        }
        EXPECT_EQ(std::stod(value), expected->get<double>()) << key;
        EXPECT_EQ(text, with_digits(expected->get<double>(), shown_digits(text))) << key << " shown as " << text;
      }
    }
    return cells.size();
  }

  static size_t svg_files(const fs::path& dir) {
    size_t count = 0;
    for (const auto& entry : fs::directory_iterator(dir)) count += entry.path().extension() == ".svg";
    return count;
  }

  static inline std::string chromium_;
  static inline fs::path profile_;
  static inline std::unique_ptr<Directories> directories_;
  static inline std::unique_ptr<DevtoolsPipe> browser_;
  std::string video_state_;
};

TEST_F(ReportInBrowser, RunReportLoadsOfflineAndShowsSummaryJsonsFigures) {
  std::vector<std::string> problems;
  const std::string session = open(directories_->run / "report.html", problems);
  for (const std::string& p : problems) ADD_FAILURE() << p;
  EXPECT_EQ(video_state_, "loaded 320x180");
  expect_images_load(session, svg_files(directories_->run));
  const size_t figures = expect_figures_equal(session, directories_->run / "summary.json");
  // outcome, the counts, and mean, spread, prediction of flight, position and phase per arm.
  EXPECT_GE(figures, 25u);
  EXPECT_EQ(evaluate(session, "document.querySelector('[data-key=\"steady_state.flight_mean_s\"]') !== null"), true);
}

TEST_F(ReportInBrowser, PlayerStoppedAtImpactTenDrawsThePuckWhereImpactsCsvPutsIt) {
  std::vector<std::string> problems;
  const std::string session = open(directories_->run / "report.html", problems);
  for (const std::string& p : problems) ADD_FAILURE() << p;
  EXPECT_EQ(evaluate(session, R"((() => { for (let i = 0; i < 10; ++i) document.getElementById('player-next').click();
                                          return document.getElementById('player-status').dataset.impactK; })())"),
            "10");
  const json layout = json::parse(evaluate(session, R"((() => { const c = document.getElementById('player-canvas');
      c.scrollIntoView(); const r = c.getBoundingClientRect();
      return JSON.stringify({x: r.left + window.scrollX, y: r.top + window.scrollY, w: r.width, h: r.height,
        width: Number(c.dataset.width), scale: Number(c.dataset.scalePxPerM),
        ox: Number(c.dataset.originX), oy: Number(c.dataset.originY)}); })())")
                                      .get<std::string>());
  // The clip on whole pixels (the canvas may start at a fraction of one).
  const double clip_x = std::floor(layout["x"].get<double>()), clip_y = std::floor(layout["y"].get<double>());
  const json shot = browser_->call("Page.captureScreenshot",
                                   {{"format", "png"},
                                    {"captureBeyondViewport", true},
                                    {"clip",
                                     {{"x", clip_x}, {"y", clip_y}, {"width", std::ceil(layout["w"].get<double>()) + 1},
                                      {"height", std::ceil(layout["h"].get<double>()) + 1}, {"scale", 1}}}},
                                   session, std::chrono::seconds(60));
  const RgbImage image = decode_png(base64_decode(shot["data"].get<std::string>()));
  // The puck: its red disc, its yellow spin mark and the blend of the two
  // along the mark's edges (the palette of docs/rendering.md): strong red,
  // little blue. Nothing else drawn is (grey table, green, white-flashed or
  // purple arms, blue ghost, dark motors).
  double sx = 0, sy = 0, count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.at(x, y);
      if (p[0] > 150 && p[2] < 120 && p[0] - p[2] > 60) {
        sx += x + 0.5;
        sy += y + 0.5;
        ++count;
      }
    }
  ASSERT_GT(count, 0) << "no puck in the screenshot";
  // impacts.csv's true impact 10, through the canvas's mapping.
  std::ifstream csv(directories_->run / "impacts.csv");
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> header;
  std::stringstream names(line);
  for (std::string name; std::getline(names, name, ',');) header.push_back(name);
  const auto column = [&](const std::string& name) {
    return static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  double x_m = NAN, y_m = NAN;
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells[column("source")] == "true" && cells[column("k")] == "10") {
      x_m = std::stod(cells[column("x_m")]);
      y_m = std::stod(cells[column("y_m")]);
    }
  }
  ASSERT_TRUE(std::isfinite(x_m) && std::isfinite(y_m)) << "impacts.csv has no state for impact 10";
  const double zoom = layout["w"].get<double>() / layout["width"].get<double>(), scale = layout["scale"];
  const double expected_x = layout["x"].get<double>() - clip_x + (layout["ox"].get<double>() + scale * x_m) * zoom;
  const double expected_y = layout["y"].get<double>() - clip_y + (layout["oy"].get<double>() - scale * y_m) * zoom;
  const double error = std::hypot(sx / count - expected_x, sy / count - expected_y);
  EXPECT_LT(error, 2.0) << "puck drawn at (" << sx / count << ", " << sy / count << ") px, impacts.csv puts it at ("
                        << expected_x << ", " << expected_y << ")";
  // The disc's area, so that what was measured is the puck and all of it.
  const double radius_px = read_json(directories_->run / "recording.json")["geometry"]["puck_radius_m"].get<double>() *
                           scale * zoom;
  EXPECT_NEAR(count, M_PI * radius_px * radius_px, 0.15 * M_PI * radius_px * radius_px);
  std::printf("puck at impact 10: drawn at (%.2f, %.2f) px, impacts.csv's position (%.2f, %.2f) px: %.2f px apart "
              "(bound 2 px); radius %.1f px, %.0f puck pixels\n",
              sx / count, sy / count, expected_x, expected_y, error, radius_px, count);
}

TEST_F(ReportInBrowser, CompareReportShowsCompareJsonsFiguresSideBySide) {
  std::vector<std::string> problems;
  const std::string session = open(directories_->compare / "report.html", problems);
  for (const std::string& p : problems) ADD_FAILURE() << p;
  EXPECT_EQ(video_state_, "no video");
  expect_images_load(session, svg_files(directories_->compare));
  // 2 counts and 16 statistics for 2 models over 2 windows, the steady state, the spectral radii.
  EXPECT_GE(expect_figures_equal(session, directories_->compare / "compare.json"), 72u + 20u);
  EXPECT_EQ(evaluate(session, "document.querySelectorAll('table.eigenvalues tbody tr').length"), 7);
}

TEST_F(ReportInBrowser, SweepReportMapsEveryCellWithItsVerdictAndRecord) {
  std::vector<std::string> problems;
  const std::string session = open(directories_->sweep / "report.html", problems);
  for (const std::string& p : problems) ADD_FAILURE() << p;
  expect_images_load(session, svg_files(directories_->sweep) + 1);
  EXPECT_GE(expect_figures_equal(session, directories_->sweep / "sweep.json"), 6u);
  const json cells = json::parse(evaluate(session, R"(JSON.stringify(Array.from(
      document.querySelectorAll('.sweep-map rect.cell')).map(r => ({index: r.dataset.index,
      simulated: r.dataset.simulated, title: r.querySelector('title').textContent,
      href: r.parentElement.getAttribute('href')}))))")
                                     .get<std::string>());
  ASSERT_EQ(cells.size(), 9u);
  // map.csv's verdicts, by cell index.
  std::map<std::string, std::string> agrees, exists;
  {
    std::ifstream csv(directories_->sweep / "map.csv");
    std::string line;
    std::getline(csv, line);
    ASSERT_EQ(line, "index,x,y,simulated,analytic_exists,analytic_spectral_radius,analytic_stable,agrees");
    while (std::getline(csv, line)) {
      std::vector<std::string> c;
      std::stringstream row(line);
      for (std::string cell; std::getline(row, cell, ',');) c.push_back(cell);
      ASSERT_EQ(c.size(), 8u) << line;
      agrees[c[0]] = c[7];
      exists[c[0]] = c[4];
    }
  }
  for (const json& cell : cells) {
    const std::string index = cell["index"], title = cell["title"];
    EXPECT_NE(title.find(agrees[index] == "yes" ? "\nagrees" : "\ndisagrees"), std::string::npos) << title;
    EXPECT_EQ(title.find("no orbit") == std::string::npos, exists[index] == "yes") << title;
    const json record = read_json(directories_->sweep / cell["href"].get<std::string>());
    EXPECT_EQ(std::to_string(record["index"].get<int>()), cell["index"].get<std::string>());
    EXPECT_NE(cell["title"].get<std::string>().find("simulated: " + cell["simulated"].get<std::string>()),
              std::string::npos)
        << cell["title"];
  }
}

}  // namespace
}  // namespace wiper::test
