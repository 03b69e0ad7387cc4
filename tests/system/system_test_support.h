#pragma once

// Helpers of the system tests: run commands and scripts, read their JSON files, compare run
// records, look at processes and /dev/shm.

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace igmpc::system_test {

/// The repository and the folder of the built binaries.
std::string sourceDir();
std::string binDir();

/// A fresh folder for one test's run (under the build tree).
std::string freshRunDir(const std::string& name);

/// Runs `command` through /bin/sh; returns its exit status (-1 if it did not exit normally).
int run(const std::string& command);
/// Runs `command` and returns what it printed on stdout.
std::string output(const std::string& command);

/// The scenario file of the repository, for example "geolocation_paper".
std::string scenario(const std::string& name);

/// deploy/launch-local.sh SCENARIO with the test's binaries, output folder and domain, plus
/// `flags`, with its output appended to DIR/launch.log. Returns its exit status.
int launchLocal(const std::string& scenario_file, const std::string& out_dir, int domain,
                const std::string& flags);

/// `igmpc run` in this process's build: DIR/run.json. Returns its exit status.
int runInProcess(const std::string& scenario_file, const std::string& out_dir,
                 const std::string& flags);

nlohmann::json readJson(const std::string& path);
std::string readText(const std::string& path);

/// Differences between two run records beyond `tolerance` (relative to max(1, |a|)), timing
/// fields (planning_seconds) aside; empty when they agree. Each names the JSON path.
/// Expects DIR/run.json of both runs to agree to 1e-9 (timing fields aside), naming the first
/// difference.
void expectSameRun(const std::string& expected_dir, const std::string& actual_dir);

/// The launch.log of a run directory (what launch-local.sh printed), for failure messages.
std::string launchLog(const std::string& dir);

std::vector<std::string> runRecordDifferences(const nlohmann::json& expected,
                                              const nlohmann::json& actual, double tolerance);

/// A DDS domain for this test process, away from launch-local.sh's own defaults.
int testDomain();

/// Names of /dev/shm files Fast DDS made (fastrtps_*).
std::set<std::string> sharedMemoryFiles();
/// Process ids whose command line contains `text`.
std::vector<int> processesMentioning(const std::string& text);

}  // namespace igmpc::system_test
