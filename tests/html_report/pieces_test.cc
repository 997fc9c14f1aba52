// The report's pieces: escaping, numbers, inline SVG, strict readers whose
// errors name the file and the line, the directory's kind.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>

#include "html_report/csv_file.h"
#include "html_report/directory_files.h"
#include "html_report/html.h"
#include "html_report/inline_svg.h"
#include "html_report/input_error.h"
#include "html_report/json_file.h"
#include "html_report/write_report.h"

namespace wiper::html_report {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("wiper-html-pieces-" + std::to_string(::getpid()));
  TempDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
    return path / name;
  }
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ReportInputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(HtmlText, EscapesMarkupAndNeverClosesAScript) {
  EXPECT_EQ(escape("<a href=\"x\">&'"), "&lt;a href=&quot;x&quot;&gt;&amp;&#39;");
  const std::string json = escape_script(R"({"reason": "</script><script>alert(1)</script>"})");
  EXPECT_EQ(json.find("</"), std::string::npos);
  EXPECT_NE(json.find("<\\/script>"), std::string::npos);
}

TEST(HtmlText, NumbersAreShownRoundedAndKeptExact) {
  EXPECT_EQ(display_number(0.49999371), "0.499994");
  EXPECT_EQ(display_number(NAN), "n/a");
  EXPECT_EQ(display_number(20, 10), "20");
  EXPECT_EQ(exact_number(0.1), "0.1");
  EXPECT_EQ(std::stod(exact_number(0.49999371234567891)), 0.49999371234567891);
  EXPECT_EQ(exact_number(NAN), "null");
}

TEST(InlineSvg, PrefixesIdsAndReferencesAndDropsPrologAndScripts) {
  const std::string svg =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE svg>\n<svg><defs><path id='gpPt0' d='M0,0'/></defs>"
      "<use xlink:href='#gpPt0'/><rect fill=\"url(#grad)\" id=\"grad\"/><script>alert(1)</script>"
      "<script href=\"x.js\"/></svg>";
  const std::string inlined = inline_svg(svg, "p3", "a.svg");
  EXPECT_EQ(inlined.rfind("<svg>", 0), 0u) << inlined;
  EXPECT_NE(inlined.find("id='p3-gpPt0'"), std::string::npos);
  EXPECT_NE(inlined.find("href='#p3-gpPt0'"), std::string::npos);
  EXPECT_NE(inlined.find("url(#p3-grad)"), std::string::npos);
  EXPECT_NE(inlined.find("id=\"p3-grad\""), std::string::npos);
  EXPECT_EQ(inlined.find("script"), std::string::npos) << inlined;
  EXPECT_NE(error_of([] { inline_svg("<html/>", "p", "dir/b.svg"); }).find("dir/b.svg: no <svg> element"),
            std::string::npos);
}

TEST(CsvFile, ReadsColumnsByNameAndNamesTheLineOfABadCell) {
  const TempDir d;
  const fs::path good = d.write("t.csv", "t_s,x_m\n0,nan\n0.5,1e-3\n");
  const CsvFile csv(good, "run/t.csv");
  ASSERT_EQ(csv.rows(), 2u);
  EXPECT_TRUE(std::isnan(csv.number(0, "x_m")));
  EXPECT_EQ(csv.number(1, "x_m"), 1e-3);
  EXPECT_EQ(error_of([&] { csv.number(0, "x_m", false); }), "run/t.csv:2: column x_m: \"nan\" is not a number; "
                                                            "expected a finite number in C locale");
  EXPECT_EQ(error_of([&] { csv.number(0, "y_m"); }), "run/t.csv:1: no column y_m; expected a header naming it");
  const fs::path bad = d.write("b.csv", "t_s,x_m\n0,1\n0.5,1.2.3\n");
  const CsvFile b(bad, "run/b.csv");
  EXPECT_NE(error_of([&] { b.number(1, "x_m"); }).find("run/b.csv:3: column x_m: \"1.2.3\" is not a number"),
            std::string::npos);
  const fs::path short_row = d.write("s.csv", "t_s,x_m\n0,1\n0.5\n");
  EXPECT_EQ(error_of([&] { CsvFile(short_row, "s.csv"); }), "s.csv:3: 1 cells; expected 2 as in the header");
  EXPECT_EQ(error_of([&] { CsvFile(d.path / "none.csv", "none.csv"); }), "none.csv: cannot be read; expected a CSV file");
}

TEST(JsonFile, NamesTheLineOfASyntaxErrorAndOfAMistypedKey) {
  const TempDir d;
  const fs::path broken = d.write("s.json", "{\n  \"outcome\": \"lost\",\n  \"true_impacts\": 12,\n  \"end\": ]\n}\n");
  EXPECT_NE(error_of([&] { JsonFile(broken, "run/s.json"); }).find("run/s.json:4: not valid JSON"), std::string::npos);
  const fs::path typed = d.write("t.json", "{\n  \"outcome\": \"lost\",\n  \"steady_state\": {\n    \"flight_mean_s\": \"x\"\n  }\n}\n");
  const JsonFile file(typed, "run/t.json");
  EXPECT_EQ(error_of([&] { file.number_or_nan("steady_state.flight_mean_s"); }),
            "run/t.json:4: key steady_state.flight_mean_s: \"x\" is not a number; expected a number or null");
  EXPECT_EQ(error_of([&] { file.text("steady_state.reason"); }),
            "run/t.json:3: key steady_state.reason: missing; expected the key in run/t.json");
  EXPECT_EQ(file.text("outcome"), "lost");
}

TEST(ReportDirectory, RefusesADirectoryOfNoKnownKind) {
  const TempDir d;
  d.write("notes.txt", "hello");
  const std::string error = error_of([&] { directory_kind(d.path); });
  EXPECT_NE(error.find(d.path.string() + ": neither a run, a compare nor a sweep directory"), std::string::npos)
      << error;
  d.write("sweep.json", "{}");
  EXPECT_EQ(directory_kind(d.path), DirectoryKind::kSweep);
  d.write("compare.json", "{}");
  EXPECT_EQ(directory_kind(d.path), DirectoryKind::kCompare);
}

TEST(ReportDirectory, LinksAreRelativeAndPercentEncoded) {
  EXPECT_EQ(relative_url("/a/b/my video.mp4", "/a/b"), "my%20video.mp4");
  EXPECT_EQ(relative_url("/a/out/x.mp4", "/a/b/run"), "../../out/x.mp4");
}

}  // namespace
}  // namespace wiper::html_report
