// SPDX-License-Identifier: Apache-2.0
// System tests of the secured runtime (docs/security.md): DDS-Security authentication, access
// control and encryption between real processes, with the test PKI of
// deploy/security/make-test-pki.sh.
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/if_ether.h>
#include <linux/if_packet.h>
#include <sched.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "system_test_support.h"

namespace igmpc::system_test {
namespace {

using nlohmann::json;

// Secured missions run over UDP: over shared memory, Fast DDS 2.9 more often never completes the
// secure discovery of one pair of participants (measured in docs/security.md).
const std::string kSecureMission = "--steps 20 --network udp --secure ";

// deploy/security/make-test-pki.sh DIR for the two robots of geolocation_paper, with `flags`.
std::string makePki(const std::string& name, const std::string& flags = "") {
  const std::string dir = freshRunDir(name);
  EXPECT_EQ(run(sourceDir() + "/deploy/security/make-test-pki.sh " + dir + " --robots 2 " + flags +
                " >" + dir + "/make-test-pki.log 2>&1"),
            0)
      << readText(dir + "/make-test-pki.log");
  return dir;
}

// The number of `topic` samples each agent of `run_dir` published, summed.
long agentsPublished(const std::string& run_dir, const std::string& topic) {
  long total = 0;
  for (const std::string agent : {"agent-0", "agent-1"}) {
    const json published = readJson(run_dir + "/" + agent + ".json")["messages"]["published"];
    total += published.value(topic, 0L);
  }
  return total;
}

// Starts igmpc-fault-injector with `flags` in a thread (its exit status in `status`) and waits
// until it has published (or failed), so the mission starts after it is on the domain.
std::thread startInjector(const std::string& flags, const std::string& log_file, int* status) {
  std::thread injector([=] {
    *status = run(binDir() + "/igmpc-fault-injector " + flags + " >" + log_file + " 2>&1");
  });
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (readText(log_file).find("fault injector:") == std::string::npos &&
         std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return injector;
}

std::string injectorFlags(int domain) {
  return "--domain " + std::to_string(domain) + " --qos " + sourceDir() +
         "/deploy/fastdds_profiles.xml --step 50";
}

TEST(SecureLockstep, GeolocationRunEqualsInProcessRun) {
  const std::string in_process = freshRunDir("secure-in-process");
  const std::string distributed = freshRunDir("secure-distributed");
  // An empty folder: launch-local.sh makes the PKI into it first.
  const std::string pki = freshRunDir("secure-launch-pki");
  ASSERT_EQ(runInProcess(scenario("geolocation_paper"), in_process, "--steps 20"), 0);
  ASSERT_EQ(
      launchLocal(scenario("geolocation_paper"), distributed, testDomain(), kSecureMission + pki),
      0)
      << launchLog(distributed);
  EXPECT_TRUE(std::filesystem::exists(pki + "/permissions-agent-1.p7s"));
  EXPECT_NE(readText(distributed + "/launch.txt").find("secure " + pki), std::string::npos);
  expectSameRun(in_process, distributed);
  const json coordinator = readJson(distributed + "/coordinator.json");
  EXPECT_GT(coordinator["contributions_fused"].get<int>(), 0);
  EXPECT_EQ(coordinator["invalid_samples"].get<int>(), 0);
  EXPECT_EQ(coordinator["incomplete_fusions"].get<int>(), 0);
}

TEST(SecureLockstep, ProcessWithoutTheFilesOfItsIdentityRefusesToStart) {
  const std::string pki = makePki("secure-incomplete-pki");
  std::filesystem::remove(pki + "/agent-1.key.pem");
  const std::string out = freshRunDir("secure-incomplete");
  const int status =
      run(binDir() + "/igmpc-agent " + scenario("geolocation_paper") + " --robot 1 --secure " +
          pki + " --domain " + std::to_string(testDomain()) + " >" + out + "/agent.log 2>&1");
  EXPECT_EQ(status, 2);
  EXPECT_NE(readText(out + "/agent.log").find("agent-1.key.pem missing"), std::string::npos)
      << readText(out + "/agent.log");
}

TEST(SecureLockstep, PkiHoldsTheScenariosRobotsOnly) {
  // geolocation_paper with robot 1 renumbered 2147483646: launch-local.sh used to make
  // identities for every id up to the highest, 2^31 certificates.
  const std::string dir = freshRunDir("secure-huge-id");
  std::string text = readText(scenario("geolocation_paper"));
  const std::string from = "\n    id: 1\n";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "\n    id: 2147483646\n");
  const std::string file = dir + "/huge_id.textproto";
  { std::ofstream(file) << text; }
  const std::string pki = dir + "/pki";  // Missing: launch-local.sh makes it.
  const std::string out = freshRunDir("secure-huge-id-run");
  ASSERT_EQ(launchLocal(file, out, testDomain(), "--steps 3 --network udp --secure " + pki), 0)
      << launchLog(out);
  std::vector<std::string> agents;
  for (const auto& entry : std::filesystem::directory_iterator(pki)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with("agent-") && name.ends_with(".cert.pem")) agents.push_back(name);
  }
  std::sort(agents.begin(), agents.end());
  EXPECT_EQ(agents, (std::vector<std::string>{"agent-0.cert.pem", "agent-2147483646.cert.pem"}));
  EXPECT_TRUE(std::filesystem::exists(out + "/agent-2147483646.json"));
}

TEST(SecureLockstep, PermissionRefusalIsReportedAsSuch) {
  // Agent 1's permissions, signed by the permissions CA, without the heartbeat topic: access
  // control refuses it the writer.
  const std::string pki = makePki("secure-refused-pki");
  const std::string permissions = pki + "/permissions-agent-1";
  std::string xml = readText(permissions + ".xml");
  const std::string topic = "<topic>igmpc/heartbeat</topic>";
  ASSERT_NE(xml.find(topic), std::string::npos);
  xml.erase(xml.find(topic), topic.size());
  { std::ofstream(permissions + ".xml") << xml; }
  ASSERT_EQ(run("openssl smime -sign -text -in " + permissions + ".xml -out " + permissions +
                ".p7s -signer " + pki + "/permissions_ca.pem -inkey " + pki +
                "/ca/permissions_ca.key.pem"),
            0);
  const std::string out = freshRunDir("secure-refused");
  const int status = run(binDir() + "/igmpc-agent " + scenario("geolocation_paper") +
                         " --robot 1 --network udp" + " --secure " + pki + " --domain " +
                         std::to_string(testDomain()) + " >" + out + "/agent.log 2>&1");
  const std::string log = readText(out + "/agent.log");
  EXPECT_NE(status, 0);
  EXPECT_NE(log.find("no writer for igmpc/heartbeat in partition robot-1: refused by DDS-Security "
                     "access control: the permissions of identity 'agent-1' (" +
                     pki + "/permissions-agent-1.p7s)"),
            std::string::npos)
      << log;
  EXPECT_EQ(log.find("QoS profiles"), std::string::npos) << log;
}

TEST(SecureFaultInjection, ParticipantsWithoutCertificateOrFromAnotherCaInjectNothing) {
  const std::string in_process = freshRunDir("secure-outsiders-in-process");
  const std::string distributed = freshRunDir("secure-outsiders-distributed");
  const std::string pki = makePki("secure-outsiders-pki");
  // Another CA's complete PKI, of another organisation. With the members' very subject names it
  // injects nothing either, but Fast DDS 2.9 then often never discovers the member whose name
  // it carries (docs/security.md): a denial of service, not what this test is about.
  const std::string rogue = makePki("secure-outsiders-rogue-pki", "--org igmpc-rogue");
  const int domain = testDomain();
  ASSERT_EQ(runInProcess(scenario("geolocation_paper"), in_process, "--steps 20"), 0);
  // Both stay on the domain (waiting for a contribution reader that never matches them) for
  // longer than the mission, then exit 1.
  int plain_status = -2, rogue_status = -2;
  std::thread plain = startInjector(injectorFlags(domain) + " --wait 12",
                                    distributed + "/injector-plain.log", &plain_status);
  std::thread rogue_injector =
      startInjector(injectorFlags(domain) + " --wait 12 --secure " + rogue + " --identity agent-0",
                    distributed + "/injector-rogue.log", &rogue_status);
  const int status =
      launchLocal(scenario("geolocation_paper"), distributed, domain,
                  kSecureMission + pki + " --simulator-arg --start-delay --simulator-arg 3");
  plain.join();
  rogue_injector.join();
  ASSERT_EQ(status, 0) << launchLog(distributed);
  for (const std::string log : {"injector-plain.log", "injector-rogue.log"}) {
    const std::string text = readText(distributed + "/" + log);
    EXPECT_NE(text.find("4 bad contributions published"), std::string::npos) << log << text;
    EXPECT_NE(text.find("no contribution reader matched"), std::string::npos) << log << text;
  }
  EXPECT_EQ(plain_status, 1);
  EXPECT_EQ(rogue_status, 1);
  // Not one of their samples reached the coordinator: it received exactly what the agents sent.
  const json coordinator = readJson(distributed + "/coordinator.json");
  EXPECT_FALSE(coordinator["drops"].contains("contribution")) << coordinator["drops"].dump();
  EXPECT_EQ(coordinator["invalid_samples"].get<int>(), 0);
  const long sent = agentsPublished(distributed, "contribution");
  EXPECT_GT(sent, 0);
  EXPECT_EQ(coordinator["messages"]["received"].value("contribution", 0L), sent);
  EXPECT_EQ(coordinator["contributions_fused"].get<long>(), sent);
  expectSameRun(in_process, distributed);
}

TEST(SecureFaultInjection, AgentCannotPublishAsAnotherRobot) {
  const std::string in_process = freshRunDir("secure-impostor-in-process");
  const std::string distributed = freshRunDir("secure-impostor-distributed");
  const std::string pki = makePki("secure-impostor-pki");
  const int domain = testDomain();
  ASSERT_EQ(runInProcess(scenario("geolocation_paper"), in_process, "--steps 20"), 0);
  // Access control: agent 1's permissions refuse it a writer in robot 0's partition.
  const std::string refused_log = distributed + "/injector-refused.log";
  EXPECT_EQ(
      run(binDir() + "/igmpc-fault-injector " + injectorFlags(domain) + " --wait 1 --secure " +
          pki + " --identity agent-1 --partition robot-0 >" + refused_log + " 2>&1"),
      1);
  EXPECT_NE(readText(refused_log).find("no writer"), std::string::npos) << readText(refused_log);
  // In its own partition it may write, but samples naming robot 0 are dropped by the readers.
  int status_impostor = -2;
  // Of this very mission (its tag), so that only the partition check can refuse the samples.
  std::thread impostor = startInjector(
      injectorFlags(domain) + " --robot 0 --secure " + pki + " --identity agent-1 --scenario " +
          scenario("geolocation_paper") + " --run-id impostor --steps 20",
      distributed + "/injector-impostor.log", &status_impostor);
  const int status = launchLocal(scenario("geolocation_paper"), distributed, domain,
                                 kSecureMission + pki +
                                     " --run-id impostor --simulator-arg --start-delay "
                                     "--simulator-arg 3");
  impostor.join();
  ASSERT_EQ(status, 0) << launchLog(distributed);
  EXPECT_EQ(status_impostor, 0) << readText(distributed + "/injector-impostor.log");
  const json drops = readJson(distributed + "/coordinator.json")["drops"];
  ASSERT_TRUE(drops.contains("contribution")) << drops.dump();
  // Three name robot 0 (checked after the wire checks); the fourth fails those first.
  EXPECT_EQ(drops["contribution"].value("wrong_publisher", 0), 3) << drops.dump();
  EXPECT_EQ(drops["contribution"].value("wrong_size", 0), 1) << drops.dump();
  EXPECT_EQ(drops["contribution"].value("non_finite", 0), 0) << drops.dump();
  expectSameRun(in_process, distributed);
}

// Every frame seen on the interfaces of a network namespace, captured with an AF_PACKET socket
// opened from a thread that joined the namespace (no tcpdump needed).
class PacketCapture {
 public:
  explicit PacketCapture(const std::string& netns) {
    const int netns_fd = ::open(("/var/run/netns/" + netns).c_str(), O_RDONLY);
    if (netns_fd < 0) {
      error_ = "cannot open the namespace " + netns;
      return;
    }
    std::atomic<bool> ready = false;
    thread_ = std::thread([this, netns_fd, &ready] {
      if (::setns(netns_fd, CLONE_NEWNET) == 0) {
        socket_ = ::socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL));
      }
      ::close(netns_fd);
      if (socket_ < 0) error_ = "no AF_PACKET socket in the namespace";
      timeval timeout{0, 100'000};
      ::setsockopt(socket_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));
      ready = true;
      if (socket_ < 0) return;
      char frame[65536];
      while (!stop_) {
        const ssize_t size = ::recv(socket_, frame, sizeof(frame), 0);
        if (size > 0) bytes_.append(frame, static_cast<std::size_t>(size));
      }
      ::close(socket_);
    });
    while (!ready) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  PacketCapture(const PacketCapture&) = delete;
  PacketCapture& operator=(const PacketCapture&) = delete;
  ~PacketCapture() { stop(); }

  /// Ends the capture; bytes() is complete afterwards.
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  const std::string& bytes() const { return bytes_; }
  const std::string& error() const { return error_; }

 private:
  std::thread thread_;
  std::atomic<bool> stop_ = false;
  int socket_ = -1;
  std::string bytes_;
  std::string error_;
};

// A network namespace with only its own loopback, multicast on (Fast DDS discovers by
// multicast), deleted at the end.
class LoopbackNamespace {
 public:
  LoopbackNamespace() : name("igmpc-secure-" + std::to_string(::getpid())) {
    for (const std::string& step : {"ip netns add " + name, "ip -n " + name + " link set lo up",
                                    "ip -n " + name + " link set lo multicast on",
                                    "ip -n " + name + " route add 224.0.0.0/4 dev lo"}) {
      if (run(step + " 2>&1") != 0) {
        error = "failed: " + step;
        return;
      }
    }
  }
  LoopbackNamespace(const LoopbackNamespace&) = delete;
  LoopbackNamespace& operator=(const LoopbackNamespace&) = delete;
  ~LoopbackNamespace() { run("ip netns del " + name + " 2>/dev/null"); }

  std::string name;
  std::string error;
};

TEST(SecureTraffic, CapturedUdpPayloadsHoldNoPlaintext) {
  // The scenario's name travels in every heartbeat: in the clear without security.
  const std::string plaintext = "geolocation_paper";
  const LoopbackNamespace netns;
  ASSERT_TRUE(netns.error.empty()) << netns.error;
  const std::string in_process = freshRunDir("secure-capture-in-process");
  ASSERT_EQ(runInProcess(scenario("geolocation_paper"), in_process, "--steps 5"), 0);
  const std::string flags =
      "--steps 5 --network udp --core-netns " + netns.name + " --agent-netns " + netns.name;

  const std::string plain = freshRunDir("secure-capture-plain");
  PacketCapture plain_capture(netns.name);
  ASSERT_TRUE(plain_capture.error().empty()) << plain_capture.error();
  ASSERT_EQ(launchLocal(scenario("geolocation_paper"), plain, testDomain(), flags), 0)
      << launchLog(plain);
  plain_capture.stop();
  EXPECT_GT(plain_capture.bytes().size(), 10000u);
  EXPECT_NE(plain_capture.bytes().find(plaintext), std::string::npos)
      << "the check would see plaintext";

  const std::string pki = makePki("secure-capture-pki");
  const std::string secured = freshRunDir("secure-capture-secured");
  PacketCapture secured_capture(netns.name);
  ASSERT_TRUE(secured_capture.error().empty()) << secured_capture.error();
  ASSERT_EQ(
      launchLocal(scenario("geolocation_paper"), secured, testDomain(), flags + " --secure " + pki),
      0)
      << launchLog(secured);
  secured_capture.stop();
  EXPECT_GT(secured_capture.bytes().size(), 10000u);
  EXPECT_EQ(secured_capture.bytes().find(plaintext), std::string::npos);
  // What security does not hide (docs/security.md): the handshake carries each process's signed
  // permissions document in the clear, so its topic names and partitions.
  EXPECT_NE(secured_capture.bytes().find("<topic>igmpc/heartbeat</topic>"), std::string::npos);
  EXPECT_NE(secured_capture.bytes().find("<partition>robot-0</partition>"), std::string::npos);
  expectSameRun(in_process, secured);
}

}  // namespace
}  // namespace igmpc::system_test
