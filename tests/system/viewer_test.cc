// SPDX-License-Identifier: Apache-2.0
// igmpc-viewer attached to real missions over Fast DDS: the npm Foxglove client
// (tests/viewer/foxglove_client.mjs, @foxglove/ws-protocol) receives every step of a lockstep
// run and the run equals `igmpc run`; headless Chromium sees the page of a real-time
// `launch-local.sh --view` advance.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <thread>

#include "system_test_support.h"

namespace igmpc::system_test {
namespace {

/// A port no other test process uses: one per DDS domain, which each test process holds alone.
int viewerPort() { return 30000 + testDomain(); }

bool logContains(const std::string& path, const std::string& text) {
  return std::filesystem::exists(path) && readText(path).find(text) != std::string::npos;
}

/// What the page shows, read from a DOM that headless Chromium dumped.
struct PageState {
  int step = -1;
  double uav_x = NAN, uav_y = NAN;  // UAV 0
  // UAV 0's row of the UAV table; -1: not on the page.
  int fallback_steps = -1, late_plans = -1, off_plan_steps = -1;
  // The viewer's own drops; -1: not on the page.
  int drops_total = -1, drops_invalid = -1, drops_foreign_mission = -1;
};

PageState pageState(const std::string& dom) {
  PageState state;
  std::smatch match;
  const std::regex uav_0_row(
      R"re(id="uav-row-0" data-fallback-steps="(\d+)" data-late-plans="(\d+)" data-off-plan-steps="(\d+)")re");
  if (std::regex_search(dom, match, uav_0_row)) {
    state.fallback_steps = std::stoi(match[1]);
    state.late_plans = std::stoi(match[2]);
    state.off_plan_steps = std::stoi(match[3]);
  }
  const std::regex drops(
      R"re(id="viewer-drops" data-total="(\d+)" data-invalid="(\d+)" data-foreign-mission="(\d+)")re");
  if (std::regex_search(dom, match, drops)) {
    state.drops_total = std::stoi(match[1]);
    state.drops_invalid = std::stoi(match[2]);
    state.drops_foreign_mission = std::stoi(match[3]);
  }
  if (std::regex_search(dom, match, std::regex(R"re(id="step" data-step="(-?\d+)")re"))) {
    state.step = std::stoi(match[1]);
  }
  const std::regex uav_0(R"re(id="uav-0" data-x="([-0-9.e+]+)" data-y="([-0-9.e+]+)")re");
  if (std::regex_search(dom, match, uav_0)) {
    state.uav_x = std::stod(match[1]);
    state.uav_y = std::stod(match[2]);
  }
  return state;
}

std::string chromium(const std::string& flags, const std::string& url) {
  return "timeout 60 chromium --headless --no-sandbox --disable-gpu --virtual-time-budget=2000 " +
         flags + " " + url + " 2>/dev/null";
}

TEST(Viewer, FoxgloveClientReceivesEveryStepOfALockstepRunThatEqualsTheRunWithoutIt) {
  const std::string in_process = freshRunDir("viewer-lockstep-in-process");
  const std::string distributed = freshRunDir("viewer-lockstep-distributed");
  const std::string scenario_file = scenario("geolocation_paper");
  const std::string run_id = "viewer-test-" + std::to_string(::getpid());
  const std::string port = std::to_string(viewerPort());
  ASSERT_EQ(runInProcess(scenario_file, in_process, "--steps 20"), 0);

  ChildProcess viewer(binDir() + "/igmpc-viewer " + scenario_file + " --steps 20 --domain " +
                          std::to_string(testDomain()) + " --run-id " + run_id + " --port " + port +
                          " --exit-when-done --announce",
                      distributed + "/viewer.log");
  ASSERT_TRUE(waitUntil([&] { return logContains(distributed + "/viewer.log", "http://"); },
                        std::chrono::seconds(20)))
      << readText(distributed + "/viewer.log");
  ChildProcess client(std::string(IGMPC_NODE) + " " + IGMPC_VIEWER_FOXGLOVE_CLIENT +
                          " ws://127.0.0.1:" + port + " 20 2 60",
                      distributed + "/foxglove-client.log");
  ASSERT_TRUE(
      waitUntil([&] { return logContains(distributed + "/foxglove-client.log", "subscribed"); },
                std::chrono::seconds(30)))
      << readText(distributed + "/foxglove-client.log");

  // The simulator holds step 0 until the viewer hears the whole mission (docs/viewer.md, "Seeing
  // every step"): a 20-step lockstep mission lasts about 2 s, and under load discovery can take
  // longer than that (CI once saw a viewer hear nothing of it).
  ASSERT_EQ(launchLocal(scenario_file, distributed, testDomain(),
                        "--steps 20 --run-id " + run_id + " --simulator-arg --wait-for-viewer"),
            0)
      << launchLog(distributed);
  EXPECT_FALSE(logContains(distributed + "/simulator.log", "starting anyway"))
      << readText(distributed + "/simulator.log");
  // Its own timeout (60 s) ends it first: its last line lists the steps it missed.
  EXPECT_EQ(client.wait(std::chrono::seconds(90)), 0)
      << readText(distributed + "/foxglove-client.log");
  EXPECT_TRUE(logContains(
      distributed + "/foxglove-client.log",
      "every step 0..20 on /igmpc/uav_poses and /igmpc/target_estimates and /igmpc/scene"))
      << readText(distributed + "/foxglove-client.log");
  EXPECT_EQ(viewer.wait(std::chrono::seconds(30)), 0) << readText(distributed + "/viewer.log");
  // Read-only: the mission with the viewer attached is the one without it.
  expectSameRun(in_process, distributed);
}

TEST(Viewer, ReplayOfARunJsonServesEveryStepAtTheGivenSpeed) {
  const std::string dir = freshRunDir("viewer-replay");
  ASSERT_EQ(runInProcess(scenario("geolocation_paper"), dir, "--steps 20"), 0);
  const std::string port = std::to_string(viewerPort());
  // 20 steps of 1.5 s at 10x: 3 s from the first listener's subscription on.
  ChildProcess viewer(binDir() + "/igmpc-viewer --replay " + dir + "/run.json --speed 10 --port " +
                          port + " --wait-for-client 60 --exit-when-done",
                      dir + "/viewer.log");
  ASSERT_TRUE(waitUntil([&] { return logContains(dir + "/viewer.log", "http://"); },
                        std::chrono::seconds(20)))
      << readText(dir + "/viewer.log");
  const auto start = std::chrono::steady_clock::now();
  ChildProcess client(std::string(IGMPC_NODE) + " " + IGMPC_VIEWER_FOXGLOVE_CLIENT +
                          " ws://127.0.0.1:" + port + " 20 2 60",
                      dir + "/foxglove-client.log");
  EXPECT_EQ(client.wait(std::chrono::seconds(60)), 0) << readText(dir + "/foxglove-client.log");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(seconds, 2.9) << "faster than 10x";
  EXPECT_LT(seconds, 20.0) << "far slower than 10x";
  EXPECT_EQ(viewer.wait(std::chrono::seconds(30)), 0) << readText(dir + "/viewer.log");
}

TEST(Viewer, PageOfARealTimeMissionShowsTheStepAndTheUavsAdvance) {
  const std::string dir = freshRunDir("viewer-realtime");
  const std::string port = std::to_string(viewerPort());
  ChildProcess launch(
      sourceDir() + "/deploy/launch-local.sh " + scenario("geolocation_paper") + " --bin " +
          binDir() + " --out " + dir + " --domain " + std::to_string(testDomain()) +
          " --mode realtime --steps 20 --timeout 120 --quiet --view --view-port " + port,
      dir + "/launch.log");
  const std::string url = "http://127.0.0.1:" + port + "/";
  ASSERT_TRUE(waitUntil([&] { return logContains(dir + "/launch.log", "viewer at " + url); },
                        std::chrono::seconds(30)))
      << launchLog(dir);
  // Until the mission runs (start-up takes a few seconds).
  ASSERT_TRUE(waitUntil([&] { return pageState(output(chromium("--dump-dom", url))).step >= 1; },
                        std::chrono::seconds(40)))
      << launchLog(dir);

  const PageState first = pageState(output(chromium("--dump-dom", url)));
  run(chromium("--window-size=1200,720 --screenshot=" + dir + "/viewer-first.png", url));
  std::this_thread::sleep_for(std::chrono::seconds(5));  // 3 steps of 1.5 s and more
  const PageState second = pageState(output(chromium("--dump-dom", url)));
  run(chromium("--window-size=1200,720 --screenshot=" + dir + "/viewer-second.png", url));

  EXPECT_GE(second.step, first.step + 2) << "the step count on the page did not advance";
  ASSERT_TRUE(std::isfinite(first.uav_x) && std::isfinite(second.uav_x));
  EXPECT_GT(std::hypot(second.uav_x - first.uav_x, second.uav_y - first.uav_y), 20.0)
      << "UAV 0 did not move on the page";
  ASSERT_TRUE(std::filesystem::exists(dir + "/viewer-first.png"));
  ASSERT_TRUE(std::filesystem::exists(dir + "/viewer-second.png"));
  EXPECT_NE(readText(dir + "/viewer-first.png"), readText(dir + "/viewer-second.png"))
      << "the two screenshots are the same picture";
  // The health the viewer can know: UAV 0's plan counts and the viewer's own drops, none of them
  // invalid or of another mission (the test's DDS domain is its own).
  EXPECT_GE(second.fallback_steps, 0) << "no fallback steps of UAV 0 on the page";
  EXPECT_GE(second.late_plans, 0) << "no late plans of UAV 0 on the page";
  EXPECT_GE(second.off_plan_steps, 0) << "no off-plan steps of UAV 0 on the page";
  EXPECT_LE(second.late_plans, second.fallback_steps) << "a late plan is a fallback step";
  EXPECT_EQ(second.drops_invalid, 0) << "the viewer's drops are not on the page, or some invalid";
  EXPECT_EQ(second.drops_foreign_mission, 0);
  EXPECT_GE(second.drops_total, 0);
  EXPECT_EQ(launch.wait(std::chrono::seconds(120)), 0) << launchLog(dir);
  // What the page counted so far of UAV 0's fallbacks, its agent counted too.
  const nlohmann::json agent = readJson(dir + "/agent-0.json");
  EXPECT_LE(second.fallback_steps, agent.at("fallback_steps").get<int>()) << agent.dump();
}

}  // namespace
}  // namespace igmpc::system_test
