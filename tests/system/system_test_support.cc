#include "system_test_support.h"

#include <gtest/gtest.h>

#include <dirent.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace igmpc::system_test {
namespace {

void compare(const nlohmann::json& expected, const nlohmann::json& actual, const std::string& path,
             double tolerance, std::vector<std::string>* differences) {
  if (differences->size() > 20) return;
  if (expected.is_number() && actual.is_number()) {
    const double a = expected.get<double>();
    const double b = actual.get<double>();
    if (!(std::abs(a - b) <= tolerance * std::max(1.0, std::abs(a)))) {
      differences->push_back(path + ": " + expected.dump() + " vs " + actual.dump());
    }
    return;
  }
  if (expected.type() != actual.type()) {
    differences->push_back(path + ": " + expected.dump() + " vs " + actual.dump());
    return;
  }
  if (expected.is_object()) {
    for (auto it = expected.begin(); it != expected.end(); ++it) {
      if (it.key() == "planning_seconds") continue;
      if (!actual.contains(it.key())) {
        differences->push_back(path + "." + it.key() + ": missing");
        continue;
      }
      compare(it.value(), actual.at(it.key()), path + "." + it.key(), tolerance, differences);
    }
    for (auto it = actual.begin(); it != actual.end(); ++it) {
      if (!expected.contains(it.key()) && it.key() != "planning_seconds") {
        differences->push_back(path + "." + it.key() + ": unexpected");
      }
    }
  } else if (expected.is_array()) {
    if (expected.size() != actual.size()) {
      differences->push_back(path + ": " + std::to_string(expected.size()) + " vs " +
                             std::to_string(actual.size()) + " elements");
      return;
    }
    for (std::size_t i = 0; i < expected.size(); ++i) {
      compare(expected[i], actual[i], path + "[" + std::to_string(i) + "]", tolerance, differences);
    }
  } else if (expected != actual) {
    differences->push_back(path + ": " + expected.dump() + " vs " + actual.dump());
  }
}

}  // namespace

std::string sourceDir() { return IGMPC_SOURCE_DIR; }
std::string binDir() { return IGMPC_BIN_DIR; }

std::string freshRunDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(IGMPC_TEST_RUNS_DIR) / (name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

std::string output(const std::string& command) {
  std::string text;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return text;
  char buffer[4096];
  while (std::size_t read = std::fread(buffer, 1, sizeof(buffer), pipe)) text.append(buffer, read);
  ::pclose(pipe);
  return text;
}

std::string scenario(const std::string& name) {
  return sourceDir() + "/scenarios/" + name + ".textproto";
}

int launchLocal(const std::string& scenario_file, const std::string& out_dir, int domain,
                const std::string& flags) {
  return run(sourceDir() + "/deploy/launch-local.sh " + scenario_file + " --bin " + binDir() +
             " --out " + out_dir + " --domain " + std::to_string(domain) + " --timeout 150 " +
             flags + " >>" + out_dir + "/launch.log 2>&1");
}

int runInProcess(const std::string& scenario_file, const std::string& out_dir,
                 const std::string& flags) {
  return run(binDir() + "/igmpc run " + scenario_file + " --out " + out_dir + " --log-level warn " +
             flags + " >" + out_dir + "/igmpc-run.log 2>&1");
}

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return nlohmann::json::parse(in);
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> runRecordDifferences(const nlohmann::json& expected,
                                              const nlohmann::json& actual, double tolerance) {
  std::vector<std::string> differences;
  compare(expected, actual, "", tolerance, &differences);
  return differences;
}

void expectSameRun(const std::string& expected_dir, const std::string& actual_dir) {
  const nlohmann::json expected = readJson(expected_dir + "/run.json");
  const nlohmann::json actual = readJson(actual_dir + "/run.json");
  const std::vector<std::string> differences = runRecordDifferences(expected, actual, 1e-9);
  EXPECT_TRUE(differences.empty())
      << differences.size()
      << " differences, first: " << (differences.empty() ? "" : differences.front());
}

std::string launchLog(const std::string& dir) { return readText(dir + "/launch.log"); }

int testDomain() { return 100 + static_cast<int>(::getpid() % 100); }

std::set<std::string> sharedMemoryFiles() {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator("/dev/shm")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("fastrtps_", 0) == 0) names.insert(name);
  }
  return names;
}

std::vector<int> processesMentioning(const std::string& text) {
  std::vector<int> pids;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(entry.path() / "cmdline", std::ios::binary);
    std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (char& c : cmdline) c = c == '\0' ? ' ' : c;
    if (cmdline.find(text) != std::string::npos && std::stoi(name) != ::getpid()) {
      pids.push_back(std::stoi(name));
    }
  }
  return pids;
}

}  // namespace igmpc::system_test
