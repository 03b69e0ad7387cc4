// SPDX-License-Identifier: Apache-2.0
#include "igmpc/scenario/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fresh_directory.h"
#include "igmpc/scenario/run_record_io.h"
#include "igmpc/scenario/scenario.h"

namespace igmpc {
namespace {

namespace fs = std::filesystem;
using test_support::freshDirectory;

/// The message readInputFile throws for `path` with a cap of `max_bytes`, or "" if it reads it.
std::string readError(const std::string& path, std::size_t max_bytes = 1000) {
  try {
    readInputFile(path, max_bytes, "a test file");
  } catch (const InputFileError& error) {
    return error.what();
  }
  return "";
}

TEST(InputFile, ReadsARegularFileWhole) {
  const fs::path directory = freshDirectory("input_file_regular");
  const std::string path = (directory / "text").string();
  std::ofstream(path) << std::string(5000, 'x') << "end";
  EXPECT_EQ(readInputFile(path, 5003, "a test file"), std::string(5000, 'x') + "end");
  std::ofstream(path, std::ios::trunc).flush();
  EXPECT_EQ(readInputFile(path, 10, "a test file"), "");
  fs::remove_all(directory);
}

TEST(InputFile, DevicesFifosAndDirectoriesAreRefusedWithoutReading) {
  const fs::path directory = freshDirectory("input_file_special");
  const std::string fifo = (directory / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // No writer ever opens the FIFO: reading it would wait for ever.
  EXPECT_EQ(readError(fifo),
            fifo + ": not a regular file (a FIFO); a test file is read from a regular file only");
  EXPECT_EQ(readError("/dev/zero"),
            "/dev/zero: not a regular file (a character device); a test file is read from a "
            "regular file only");
  EXPECT_EQ(readError(directory.string()),
            directory.string() +
                ": not a regular file (a directory); a test file is read from a regular file only");
  fs::remove_all(directory);
}

TEST(InputFile, AFileOverTheCapIsRefused) {
  const fs::path directory = freshDirectory("input_file_large");
  const std::string path = (directory / "large").string();
  std::ofstream(path) << std::string(1001, 'x');
  EXPECT_EQ(readError(path, 1000),
            path + ": larger than the 1000 bytes a test file may have (1001 bytes)");
  EXPECT_EQ(readError(path, 1001), "");
  fs::remove_all(directory);
}

TEST(InputFile, AMissingFileSaysWhy) {
  const fs::path directory = freshDirectory("input_file_missing");
  const std::string path = (directory / "missing").string();
  EXPECT_EQ(readError(path), path + ": cannot open: No such file or directory");
  fs::remove_all(directory);
}

TEST(InputFile, ScenariosAndRunRecordsAreReadThroughIt) {
  try {
    loadScenario("/dev/zero");
    FAIL() << "/dev/zero loaded as a scenario";
  } catch (const ScenarioError& error) {
    EXPECT_STREQ(error.what(),
                 "/dev/zero: not a regular file (a character device); a scenario is read from a "
                 "regular file only");
  }
  try {
    readRunRecord("/dev/zero");
    FAIL() << "/dev/zero read as a run record";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(),
                 "/dev/zero: not a regular file (a character device); a run record is read from "
                 "a regular file only");
  }
}

}  // namespace
}  // namespace igmpc
