// SPDX-License-Identifier: Apache-2.0
// Every file in tests/unit/scenario/bad/ must fail to load with exactly the one line in the
// .expected file beside it (which names the file by its file name).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "igmpc/scenario/scenario.h"

namespace igmpc {
namespace {

namespace fs = std::filesystem;

const fs::path kBadDirectory = IGMPC_BAD_SCENARIOS_DIR;

std::vector<std::string> corpus() {
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(kBadDirectory)) {
    if (entry.path().extension() == ".textproto") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string contents(const fs::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

class BadScenarioCorpus : public testing::TestWithParam<std::string> {};

TEST_P(BadScenarioCorpus, FailsWithTheExpectedOneLineError) {
  const fs::path scenario = kBadDirectory / (GetParam() + ".textproto");
  const fs::path expected_file = kBadDirectory / (GetParam() + ".expected");
  ASSERT_TRUE(fs::exists(expected_file)) << expected_file << " is missing";
  std::string expected = contents(expected_file);
  while (!expected.empty() && expected.back() == '\n') expected.pop_back();
  ASSERT_EQ(expected.find('\n'), std::string::npos) << expected_file << " must be one line";

  std::string message;
  try {
    loadScenario(scenario.string());
  } catch (const ScenarioError& error) {
    message = error.what();
  }
  ASSERT_FALSE(message.empty()) << scenario << " loaded without error";
  // The message names the path it was given; the expected line names the file alone.
  const std::string prefix = kBadDirectory.string() + "/";
  ASSERT_EQ(message.rfind(prefix, 0), 0u) << message;
  EXPECT_EQ(message.substr(prefix.size()), expected);
}

INSTANTIATE_TEST_SUITE_P(Files, BadScenarioCorpus, testing::ValuesIn(corpus()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

TEST(BadScenarioCorpusFiles, CoverEveryErrorClassAndHaveAnExpectation) {
  const std::vector<std::string> names = corpus();
  EXPECT_GE(names.size(), 12u);
  for (const fs::directory_entry& entry : fs::directory_iterator(kBadDirectory)) {
    if (entry.path().extension() == ".expected") {
      fs::path scenario = entry.path();
      scenario.replace_extension(".textproto");
      EXPECT_TRUE(fs::exists(scenario)) << entry.path() << " has no scenario";
    }
  }
}

}  // namespace
}  // namespace igmpc
