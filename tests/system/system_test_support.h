// SPDX-License-Identifier: Apache-2.0
#pragma once

// Helpers of the system tests: run commands and scripts, read their JSON files, compare run
// records, look at processes and /dev/shm.

#include <sys/types.h>

#include <chrono>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "test_domain.h"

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

/// A DDS domain no other test process is using (test_domain.h).
using test::testDomain;

/// Names of /dev/shm files Fast DDS made (fastrtps_*).
std::set<std::string> sharedMemoryFiles();
/// Process ids whose command line contains `text`.
std::vector<int> processesMentioning(const std::string& text);

/// One process a test starts and controls: `command` through bash, stdout and stderr to
/// `log_path`. Stopped on destruction if still running (SIGTERM, SIGKILL after 15 s).
class ChildProcess {
 public:
  ChildProcess(const std::string& command, const std::string& log_path);
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess();

  pid_t pid() const { return pid_; }
  void signal(int signal_number) const;
  /// Waits for the exit, at most `timeout`; the exit status, 128 + signal if killed, or -1 on
  /// timeout (then it is still running).
  int wait(std::chrono::seconds timeout);

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
};

/// Polls `done` every 50 ms until it is true (returns true) or `timeout` passed (false).
bool waitUntil(const std::function<bool()>& done, std::chrono::seconds timeout);

/// Seconds since the Unix epoch, as the runtimes record events.
double unixSeconds();

/// The process running `binary` (for example "igmpc-agent") with every one of `texts` in its
/// command line, or -1.
int processRunning(const std::string& binary, const std::vector<std::string>& texts);

/// Drops about `percent` % of the packets network namespace `ns` sends out of `device` (out of
/// every device when empty, loopback too), those it sends itself and those it forwards: nftables
/// rules in a table igmpc_loss, since this kernel has no netem. Each call adds its rules, with
/// counters of their own. Empty on success, otherwise the error.
std::string dropOutgoing(const std::string& ns, int percent, const std::string& device = "");
/// Packets the dropOutgoing rules of `ns` for `device` (for every device when empty) dropped so
/// far; -1 without such a rule.
long droppedPackets(const std::string& ns, const std::string& device = "");

/// Two network namespaces joined by a veth pair, with addresses only inside them; deleted on
/// destruction (which also deletes the veth).
class NamespacePair {
 public:
  NamespacePair();
  ~NamespacePair();
  NamespacePair(const NamespacePair&) = delete;
  NamespacePair& operator=(const NamespacePair&) = delete;

  /// Bytes through the agents' end of the veth, "rx" or "tx".
  long agentLinkBytes(const std::string& direction) const;
  /// Drops about `percent` % of every packet sent from `ns` (the free dropOutgoing below).
  static std::string dropOutgoing(const std::string& ns, int percent);
  /// Packets dropOutgoing's rule dropped so far in `ns` (-1 without the rule).
  static long droppedPackets(const std::string& ns);

  std::string core, agents, core_link, agent_link, error;
};

/// Network namespaces on one switch (a bridge in a namespace of its own), one address each
/// (10.214.0.1, .2, ...); all deleted on destruction. For faults between two of several
/// processes, such as a partition of one agent from the coordinator only.
class SwitchedNamespaces {
 public:
  explicit SwitchedNamespaces(int count);
  ~SwitchedNamespaces();
  SwitchedNamespaces(const SwitchedNamespaces&) = delete;
  SwitchedNamespaces& operator=(const SwitchedNamespaces&) = delete;

  /// Drops every packet between namespace `from` and the address of namespace `to`, both ways
  /// (an nftables table in `from`); empty on success, otherwise the error.
  std::string cut(int from, int to) const;
  /// Removes the cut made in `from`.
  std::string heal(int from) const;
  std::string address(int index) const { return "10.214.0." + std::to_string(index + 1); }

  std::vector<std::string> names;
  std::string error;

 private:
  std::string switch_name_;
};

/// Hosts on networks of their own, joined by a router: a router namespace and `leaf_count` leaf
/// namespaces, each leaf on a link (a veth) and a /24 of its own (leaf i is 10.215.<i+1>.2 on its
/// eth0, the router 10.215.<i+1>.1 on r<i>). The router forwards IPv4 between the links and every
/// leaf's default route goes through it; nothing routes multicast (no multicast route, no
/// multicast routing in the router), so a leaf's multicast reaches the router and stops there,
/// as between real networks without multicast routing. All deleted on destruction.
class RoutedNamespaces {
 public:
  explicit RoutedNamespaces(int leaf_count);
  ~RoutedNamespaces();
  RoutedNamespaces(const RoutedNamespaces&) = delete;
  RoutedNamespaces& operator=(const RoutedNamespaces&) = delete;

  std::string leafAddress(int leaf) const { return subnet(leaf) + ".2"; }
  /// The router's address on the link of `leaf`.
  std::string routerAddress(int leaf) const { return subnet(leaf) + ".1"; }
  /// The router's end of the link of `leaf` (the leaf's end is eth0).
  std::string routerDevice(int leaf) const { return std::string("r") + std::to_string(leaf); }

  /// Drops about `percent` % of the packets each way on every leaf's link: what the leaf sends
  /// to the router (in the leaf) and what the router sends or forwards to the leaf (in the
  /// router). Empty on success, otherwise the error.
  std::string dropOnLinks(int percent) const;
  /// Packets dropped so far on the link of `leaf`: from the leaf to the router, and back.
  long droppedFromLeaf(int leaf) const;
  long droppedToLeaf(int leaf) const;

  std::string router;
  std::vector<std::string> leaves;
  std::string error;

 private:
  std::string subnet(int leaf) const { return std::string("10.215.") + std::to_string(leaf + 1); }
};

}  // namespace igmpc::system_test
