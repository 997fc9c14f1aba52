// The corpus of malformed scenarios: tests/scenario/malformed/NAME.yaml must be
// refused with exactly the message in NAME.expected. Paths in messages are
// written relative to malformed/ (the test strips the directory), so the
// corpus does not depend on where the repository is. NAME.set, when present,
// holds --set assignments (one a line) applied after loading.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenario/loader.h"

namespace wiper::scenario {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(WIPER_SCENARIO_TEST_DIR) / "malformed";

std::string read_text(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  std::stringstream text;
  text << stream.rdbuf();
  return text.str();
}

std::vector<std::string> lines_of(const fs::path& path) {
  std::vector<std::string> lines;
  std::ifstream stream(path);
  for (std::string line; std::getline(stream, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

std::vector<std::string> corpus() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kCorpus))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

class Malformed : public testing::TestWithParam<std::string> {};

TEST_P(Malformed, IsRefusedWithItsExactMessage) {
  const fs::path file = kCorpus / (GetParam() + ".yaml");
  const fs::path expected_file = kCorpus / (GetParam() + ".expected");
  ASSERT_TRUE(fs::exists(expected_file)) << "no " << expected_file;
  std::string expected = read_text(expected_file);
  while (!expected.empty() && expected.back() == '\n') expected.pop_back();
  LoadOptions options;
  if (fs::exists(kCorpus / (GetParam() + ".set"))) options.overrides = lines_of(kCorpus / (GetParam() + ".set"));
  try {
    load_scenario(file, options);
    FAIL() << file << " was accepted";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(replace_all(error.what(), kCorpus.string() + "/", ""), expected);
    EXPECT_FALSE(error.where().file.empty());
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, Malformed, testing::ValuesIn(corpus()),
                         [](const testing::TestParamInfo<std::string>& param) { return param.param; });

TEST(MalformedCorpus, HoldsAtLeastThirtyCasesEachWithAnExpectation) {
  const std::vector<std::string> names = corpus();
  EXPECT_GE(names.size(), 30u);
  for (const std::string& name : names)
    EXPECT_TRUE(fs::exists(kCorpus / (name + ".expected"))) << name;
}

}  // namespace
}  // namespace wiper::scenario
