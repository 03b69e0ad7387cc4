// SPDX-License-Identifier: Apache-2.0
#include "system_test_support.h"

#include <gtest/gtest.h>

#include <dirent.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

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
      // Timing, and where the record came from (command line, start time): not numbers of
      // the run.
      if (it.key() == "planning_seconds" || it.key() == "provenance") continue;
      if (!actual.contains(it.key())) {
        differences->push_back(path + "." + it.key() + ": missing");
        continue;
      }
      compare(it.value(), actual.at(it.key()), path + "." + it.key(), tolerance, differences);
    }
    for (auto it = actual.begin(); it != actual.end(); ++it) {
      if (!expected.contains(it.key()) && it.key() != "planning_seconds" &&
          it.key() != "provenance") {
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

ChildProcess::ChildProcess(const std::string& command, const std::string& log_path) {
  const std::string line = "exec " + command + " >" + log_path + " 2>&1";
  pid_ = ::fork();
  if (pid_ == 0) {
    ::execl("/bin/bash", "bash", "-c", line.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  if (pid_ < 0) throw std::runtime_error("fork failed for: " + command);
}

ChildProcess::~ChildProcess() {
  if (reaped_ || pid_ <= 0) return;
  // SIGTERM first: launch-local.sh then stops the processes it started, rather than leave them.
  ::kill(pid_, SIGTERM);
  if (wait(std::chrono::seconds(15)) == -1) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
}

void ChildProcess::signal(int signal_number) const { ::kill(pid_, signal_number); }

int ChildProcess::wait(std::chrono::seconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (true) {
    int status = 0;
    const pid_t done = ::waitpid(pid_, &status, WNOHANG);
    if (done == pid_) {
      reaped_ = true;
      if (WIFEXITED(status)) return WEXITSTATUS(status);
      if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
      return -1;
    }
    if (std::chrono::steady_clock::now() >= until) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

bool waitUntil(const std::function<bool()>& done, std::chrono::seconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return true;
}

double unixSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

int processRunning(const std::string& binary, const std::vector<std::string>& texts) {
  for (int pid : processesMentioning(texts.front())) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline", std::ios::binary);
    std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string program = cmdline.substr(0, cmdline.find('\0'));
    for (char& c : cmdline) c = c == '\0' ? ' ' : c;
    bool all = std::filesystem::path(program).filename() == binary;
    for (const std::string& text : texts) all = all && cmdline.find(text) != std::string::npos;
    if (all) return pid;
  }
  return -1;
}

namespace {

/// Deletes the namespaces a test process left behind when it died before its destructors ran
/// (a test ctest killed at its timeout): "igmpc-...-<pid>" whose process is gone.
void removeStaleNamespaces() {
  std::istringstream list(output("ip netns list 2>/dev/null"));
  for (std::string line; std::getline(list, line);) {
    const std::string name = line.substr(0, line.find(' '));
    const std::size_t dash = name.rfind('-');
    if (name.rfind("igmpc-", 0) != 0 || dash == std::string::npos) continue;
    const std::string pid = name.substr(dash + 1);
    if (pid.empty() || pid.size() > 9 || pid.find_first_not_of("0123456789") != std::string::npos) {
      continue;
    }
    if (::kill(std::stoi(pid), 0) == 0 || errno != ESRCH) continue;
    run("ip netns del " + name + " 2>/dev/null");
  }
}

/// Runs the `ip` commands that set up a fixture's namespaces, in order, up to the first that
/// fails: empty, or "failed: " and that command.
std::string runSetup(const std::vector<std::string>& steps) {
  for (const std::string& step : steps) {
    if (run(step + " 2>&1") != 0) return "failed: " + step;
  }
  return {};
}

}  // namespace

NamespacePair::NamespacePair() {
  removeStaleNamespaces();
  const std::string id = std::to_string(::getpid());
  core = "igmpc-core-" + id;
  agents = "igmpc-agents-" + id;
  core_link = "igc" + id;
  agent_link = "iga" + id;
  const std::vector<std::string> steps = {
      "ip netns add " + core,
      "ip netns add " + agents,
      "ip link add " + core_link + " type veth peer name " + agent_link,
      "ip link set " + core_link + " netns " + core,
      "ip link set " + agent_link + " netns " + agents,
      "ip -n " + core + " addr add 10.213.7.1/24 dev " + core_link,
      "ip -n " + agents + " addr add 10.213.7.2/24 dev " + agent_link,
      "ip -n " + core + " link set lo up",
      "ip -n " + agents + " link set lo up",
      "ip -n " + core + " link set " + core_link + " up",
      "ip -n " + agents + " link set " + agent_link + " up",
      // Discovery is multicast: route it over the veth.
      "ip -n " + core + " route add 224.0.0.0/4 dev " + core_link,
      "ip -n " + agents + " route add 224.0.0.0/4 dev " + agent_link,
  };
  error = runSetup(steps);
}

NamespacePair::~NamespacePair() {
  run("ip netns del " + core + " 2>/dev/null");
  run("ip netns del " + agents + " 2>/dev/null");
}

long NamespacePair::agentLinkBytes(const std::string& direction) const {
  const std::string text = output("ip netns exec " + agents + " cat /sys/class/net/" + agent_link +
                                  "/statistics/" + direction + "_bytes");
  return text.empty() ? -1 : std::stol(text);
}

std::string NamespacePair::dropOutgoing(const std::string& ns, int percent) {
  return system_test::dropOutgoing(ns, percent);
}

long NamespacePair::droppedPackets(const std::string& ns) {
  return system_test::droppedPackets(ns);
}

std::string dropOutgoing(const std::string& ns, int percent, const std::string& device) {
  // meta random is uniform over 32 bits.
  const long long threshold = static_cast<long long>(percent / 100.0 * 4294967296.0);
  const std::string match = device.empty() ? "" : "oifname \"" + device + "\" ";
  const std::string rule = match + "meta random < " + std::to_string(threshold) + " counter drop";
  // Declaring the table and chains again is harmless: the rules add up.
  const std::string command = "ip netns exec " + ns +
                              " nft -f - 2>&1 <<'EOF'\n"
                              "table inet igmpc_loss {\n"
                              "  chain output {\n"
                              "    type filter hook output priority 0; policy accept;\n"
                              "  }\n"
                              "  chain forward {\n"
                              "    type filter hook forward priority 0; policy accept;\n"
                              "  }\n"
                              "}\n"
                              "add rule inet igmpc_loss output " +
                              rule + "\nadd rule inet igmpc_loss forward " + rule + "\nEOF";
  const std::string result = output(command);
  return result.empty() ? "" : "nft in " + ns + ": " + result;
}

long droppedPackets(const std::string& ns, const std::string& device) {
  std::istringstream rules(
      output("ip netns exec " + ns + " nft list table inet igmpc_loss 2>/dev/null"));
  const std::string match = device.empty() ? "" : "oifname \"" + device + "\" ";
  long dropped = -1;
  for (std::string line; std::getline(rules, line);) {
    const std::size_t at = line.find("counter packets ");
    if (at == std::string::npos || line.find(" drop") == std::string::npos) continue;
    if (!match.empty() && line.find(match) == std::string::npos) continue;
    dropped = std::max(dropped, 0L) + std::stol(line.substr(at + 16));
  }
  return dropped;
}

SwitchedNamespaces::SwitchedNamespaces(int count) {
  removeStaleNamespaces();
  const std::string id = std::to_string(::getpid());
  switch_name_ = "igmpc-sw-" + id;
  std::vector<std::string> steps = {
      "ip netns add " + switch_name_,
      "ip -n " + switch_name_ + " link add br0 type bridge",
      "ip -n " + switch_name_ + " link set br0 up",
  };
  for (int i = 0; i < count; ++i) {
    // (std::string(...) + std::to_string(i): GCC 12's -Wrestrict misfires on "p" + to_string.)
    const std::string index = std::to_string(i);
    const std::string ns = std::string("igmpc-n") + index + "-" + id;
    const std::string port = std::string("p") + index;
    const std::string in_ns = "ip -n " + ns + " ";
    const std::string in_switch = "ip -n " + switch_name_ + " ";
    names.push_back(ns);
    steps.push_back("ip netns add " + ns);
    steps.push_back(in_ns + "link add eth0 type veth peer name " + port + " netns " + switch_name_);
    steps.push_back(in_switch + "link set " + port + " master br0");
    steps.push_back(in_switch + "link set " + port + " up");
    steps.push_back(in_ns + "addr add " + address(i) + "/24 dev eth0");
    steps.push_back(in_ns + "link set lo up");
    steps.push_back(in_ns + "link set eth0 up");
    // Discovery is multicast: route it over the switch.
    steps.push_back(in_ns + "route add 224.0.0.0/4 dev eth0");
  }
  error = runSetup(steps);
}

SwitchedNamespaces::~SwitchedNamespaces() {
  for (const std::string& ns : names) run("ip netns del " + ns + " 2>/dev/null");
  run("ip netns del " + switch_name_ + " 2>/dev/null");
}

std::string SwitchedNamespaces::cut(int from, int to) const {
  const std::string peer = address(to);
  const std::string result = output("ip netns exec " + names[from] +
                                    " nft -f - 2>&1 <<'EOF'\n"
                                    "table inet igmpc_cut {\n"
                                    "  chain input {\n"
                                    "    type filter hook input priority 0; policy accept;\n"
                                    "    ip saddr " +
                                    peer +
                                    " counter drop\n"
                                    "  }\n"
                                    "  chain output {\n"
                                    "    type filter hook output priority 0; policy accept;\n"
                                    "    ip daddr " +
                                    peer +
                                    " counter drop\n"
                                    "  }\n"
                                    "}\n"
                                    "EOF");
  return result.empty() ? "" : "nft in " + names[from] + ": " + result;
}

std::string SwitchedNamespaces::heal(int from) const {
  const std::string result =
      output("ip netns exec " + names[from] + " nft delete table inet igmpc_cut 2>&1");
  return result.empty() ? "" : "nft in " + names[from] + ": " + result;
}

RoutedNamespaces::RoutedNamespaces(int leaf_count) {
  removeStaleNamespaces();
  const std::string id = std::to_string(::getpid());
  router = "igmpc-router-" + id;
  const std::string in_router = "ip -n " + router + " ";
  std::vector<std::string> steps = {
      "ip netns add " + router,
      in_router + "link set lo up",
      "ip netns exec " + router + " sysctl -qw net.ipv4.ip_forward=1",
  };
  for (int i = 0; i < leaf_count; ++i) {
    const std::string ns = std::string("igmpc-leaf") + std::to_string(i) + "-" + id;
    const std::string in_leaf = "ip -n " + ns + " ";
    leaves.push_back(ns);
    steps.push_back("ip netns add " + ns);
    steps.push_back(in_leaf + "link add eth0 type veth peer name " + routerDevice(i) + " netns " +
                    router);
    steps.push_back(in_router + "addr add " + routerAddress(i) + "/24 dev " + routerDevice(i));
    steps.push_back(in_router + "link set " + routerDevice(i) + " up");
    steps.push_back(in_leaf + "addr add " + leafAddress(i) + "/24 dev eth0");
    steps.push_back(in_leaf + "link set lo up");
    steps.push_back(in_leaf + "link set eth0 up");
    steps.push_back(in_leaf + "route add default via " + routerAddress(i));
  }
  error = runSetup(steps);
}

RoutedNamespaces::~RoutedNamespaces() {
  for (const std::string& ns : leaves) run("ip netns del " + ns + " 2>/dev/null");
  run("ip netns del " + router + " 2>/dev/null");
}

std::string RoutedNamespaces::dropOnLinks(int percent) const {
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    const int leaf = static_cast<int>(i);
    for (const std::string& error : {dropOutgoing(leaves[i], percent, "eth0"),
                                     dropOutgoing(router, percent, routerDevice(leaf))}) {
      if (!error.empty()) return error;
    }
  }
  return "";
}

long RoutedNamespaces::droppedFromLeaf(int leaf) const {
  return droppedPackets(leaves.at(static_cast<std::size_t>(leaf)), "eth0");
}

long RoutedNamespaces::droppedToLeaf(int leaf) const {
  return droppedPackets(router, routerDevice(leaf));
}

}  // namespace igmpc::system_test
