// SPDX-License-Identifier: Apache-2.0
// The distributed runtimes over the in-process transport: the lockstep protocol itself, without
// Fast DDS, against the in-process mission (runGeolocationMission, runSplamMission).
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>

#include <cctype>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <numeric>
#include <regex>
#include <sstream>
#include <thread>

#include "agents/geolocation_agent_node.h"
#include "agents/splam_agent_node.h"
#include "igmpc/logging.h"
#include "igmpc/runtime/in_process_transport.h"
#include "igmpc/runtime/stop_signal.h"
#include "igmpc/scenario/run_record_io.h"
#include "igmpc/scenario/scenario.h"
#include "services/coordinator/geolocation_coordinator_node.h"
#include "simulator/geolocation_simulator_node.h"
#include "simulator/splam_simulator_node.h"

namespace igmpc::runtime {
namespace {

GeolocationMissionConfig paperGeolocation(int steps) {
  const Scenario scenario = loadScenario(IGMPC_SOURCE_DIR "/scenarios/geolocation_paper.textproto");
  GeolocationMissionConfig config = std::get<GeolocationMissionConfig>(scenario.mission);
  config.steps = steps;
  return config;
}

SplamMissionConfig paperSplam(int steps) {
  const Scenario scenario = loadScenario(IGMPC_SOURCE_DIR "/scenarios/splam_paper.textproto");
  SplamMissionConfig config = std::get<SplamMissionConfig>(scenario.mission);
  config.steps = steps;
  return config;
}

SimulatorNodeOptions fastSimulator() {
  SimulatorNodeOptions options;
  options.startup_timeout_seconds = 10.0;
  options.finish_timeout_seconds = 5.0;
  options.heartbeat_period_seconds = 0.05;
  return options;
}

AgentNodeOptions agentFor(RobotId robot) {
  AgentNodeOptions options;
  options.robot = robot;
  options.heartbeat_period_seconds = 0.05;
  return options;
}

/// Delivers every contribution and detection twice, as a DDS redelivery after a reconnection
/// would.
class DuplicatingTransport final : public runtime::Transport {
 public:
  using runtime::Transport::subscribe;
  void advertise(runtime::Topic topic) override { inner_.advertise(topic); }
  void publish(const runtime::Sample& sample) override {
    inner_.publish(sample);
    const runtime::Topic topic = runtime::topicOf(sample);
    if (topic == runtime::Topic::kContribution || topic == runtime::Topic::kDetection) {
      inner_.publish(sample);
    }
  }
  runtime::SubscriptionId subscribe(runtime::Topic topic, runtime::SampleHandler handler) override {
    return inner_.subscribe(topic, std::move(handler));
  }
  void unsubscribe(runtime::SubscriptionId subscription) override {
    inner_.unsubscribe(subscription);
  }
  bool flush(std::chrono::milliseconds timeout) override { return inner_.flush(timeout); }
  const runtime::DropCounters& drops() const override { return inner_.drops(); }

 private:
  runtime::InProcessTransport inner_;
};

struct GeolocationRun {
  SimulatorReport simulator;
  CoordinatorReport coordinator;
  std::vector<AgentReport> agents;
  MissionRecord record;
};

GeolocationRun runDistributed(const GeolocationMissionConfig& config, bool with_coordinator,
                              AgentNodeOptions agent_options = {},
                              runtime::Transport* shared_transport = nullptr) {
  if (const char* level = std::getenv("IGMPC_TEST_LOG_LEVEL")) setLogLevel(level);
  runtime::resetStop();
  runtime::InProcessTransport own_transport;
  runtime::Transport& transport = shared_transport != nullptr ? *shared_transport : own_transport;
  GeolocationRun run;
  run.agents.resize(config.uavs.size());
  SimulatorNodeOptions simulator_options = fastSimulator();
  simulator_options.expect_coordinator = with_coordinator;
  GeolocationSimulatorNode simulator(config, transport, simulator_options);
  CoordinatorNodeOptions coordinator_options;
  coordinator_options.heartbeat_period_seconds = 0.05;
  GeolocationCoordinatorNode coordinator(config, transport, coordinator_options);
  std::vector<std::unique_ptr<GeolocationAgentNode>> agents;
  for (const GeolocationUavConfig& uav : config.uavs) {
    AgentNodeOptions options = agent_options;
    options.robot = uav.id;
    options.heartbeat_period_seconds = 0.05;
    agents.push_back(std::make_unique<GeolocationAgentNode>(config, transport, options));
  }
  std::vector<std::thread> threads;
  threads.emplace_back([&] { run.simulator = simulator.run(); });
  if (with_coordinator) threads.emplace_back([&] { run.coordinator = coordinator.run(); });
  for (std::size_t i = 0; i < agents.size(); ++i) {
    threads.emplace_back([&, i] { run.agents[i] = agents[i]->run(); });
  }
  for (std::thread& thread : threads) thread.join();
  if (coordinator.record()) run.record = *coordinator.record();
  return run;
}

TEST(InProcessRuntime, LockstepGeolocationRecordEqualsInProcessMission) {
  // 20 steps: the UAVs first see targets at steps 9, 10 and 16.
  const GeolocationMissionConfig config = paperGeolocation(20);
  const MissionRecord expected = runGeolocationMission(config);
  ASSERT_FALSE(expected.observations.empty());
  const GeolocationRun run = runDistributed(config, true);
  ASSERT_TRUE(run.coordinator.completed);
  EXPECT_TRUE(run.simulator.completed);
  EXPECT_EQ(run.simulator.missing_commands, 0);
  for (const AgentReport& agent : run.agents) {
    EXPECT_TRUE(agent.completed);
    EXPECT_EQ(agent.fallback_steps, 0);
  }
  EXPECT_EQ(run.coordinator.incomplete_fusions, 0);
  EXPECT_EQ(run.coordinator.drops.totalInvalid(), 0);
  EXPECT_GT(run.coordinator.contributions_fused, 0);
  // Bit for bit: the same arithmetic in the same order, only split across nodes.
  EXPECT_EQ(runRecordToJson(run.record, false), runRecordToJson(expected, false));
}

TEST(InProcessRuntime, CoordinatorLogsOneLineAStepWithTheRecordsObjective) {
  const GeolocationMissionConfig config = paperGeolocation(12);
  // Everything logged at info and above while the mission runs, into `logged`.
  std::ostringstream logged;
  const auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(logged);
  const spdlog::level::level_enum level = log()->level();
  log()->set_level(spdlog::level::info);
  log()->sinks().push_back(sink);
  const GeolocationRun run = runDistributed(config, true);
  log()->sinks().pop_back();
  log()->set_level(level);
  ASSERT_TRUE(run.coordinator.completed);

  static const std::regex line(
      "coordinator: step ([0-9]+) of 12: (\\S+) = (\\S+), fallback \\(off-plan\\) steps "
      "([0-9]+), late plans ([0-9]+)");
  const std::string text = logged.str();
  std::vector<int> steps;
  for (auto match = std::sregex_iterator(text.begin(), text.end(), line);
       match != std::sregex_iterator(); ++match) {
    const int step = std::stoi((*match)[1]);
    steps.push_back(step);
    ASSERT_LE(step, run.record.steps);
    const std::size_t k = static_cast<std::size_t>(step);
    // The objective of the belief after the step's update, as run.json holds it.
    EXPECT_EQ((*match)[2], run.record.objective_names[k]) << step;
    EXPECT_EQ((*match)[3], fmt::format("{:.6g}", run.record.objective_values[k])) << step;
    EXPECT_EQ((*match)[4], "0") << step;  // lockstep: every UAV flew the plan
    EXPECT_EQ((*match)[5], "0") << step;
  }
  std::vector<int> expected(12);
  std::iota(expected.begin(), expected.end(), 1);
  EXPECT_EQ(steps, expected) << text;
  EXPECT_EQ(run.coordinator.off_plan_steps, 0);
}

TEST(InProcessRuntime, DuplicatedContributionsAreFusedOnce) {
  const GeolocationMissionConfig config = paperGeolocation(20);
  const MissionRecord expected = runGeolocationMission(config);
  DuplicatingTransport transport;
  const GeolocationRun run = runDistributed(config, true, {}, &transport);
  ASSERT_TRUE(run.coordinator.completed);
  ASSERT_GT(run.coordinator.contributions_fused, 0);
  EXPECT_EQ(run.coordinator.duplicates,
            run.coordinator.contributions_fused + run.coordinator.detections_fused);
  EXPECT_EQ(runRecordToJson(run.record, false), runRecordToJson(expected, false));
}

TEST(InProcessRuntime, AgentsWithoutCoordinatorFlyTheirFallbackWithinConstraints) {
  const GeolocationMissionConfig config = paperGeolocation(8);
  AgentNodeOptions options;
  options.absent_coordinator_seconds = 0.01;
  options.startup_grace_seconds = 0.0;
  const GeolocationRun run = runDistributed(config, false, options);
  EXPECT_TRUE(run.simulator.completed);
  EXPECT_EQ(run.simulator.missing_commands, 0);
  for (const AgentReport& agent : run.agents) {
    EXPECT_TRUE(agent.completed);
    EXPECT_EQ(agent.fallback_steps, config.steps);
    EXPECT_EQ(agent.infeasible_fallbacks, 0);
    for (const AgentStepRecord& step : agent.steps) {
      if (step.step < config.steps) {
        EXPECT_TRUE(step.fallback && step.feasible) << step.step;
      }
    }
  }
  // Every true pose stays inside the working area.
  for (const auto& step : run.simulator.poses) {
    for (const std::vector<double>& pose : step) {
      EXPECT_TRUE(config.area.contains(Eigen::Vector2d(pose[0], pose[1])));
    }
  }
}

TEST(InProcessRuntime, LockstepSplamRecordEqualsInProcessMission) {
  const SplamMissionConfig config = paperSplam(12);
  const MissionRecord expected = runSplamMission(config);
  runtime::resetStop();
  runtime::InProcessTransport transport;
  SplamSimulatorNode simulator(config, transport, fastSimulator());
  SplamAgentNode agent(config, transport, agentFor(config.robot));
  SimulatorReport simulator_report;
  AgentReport agent_report;
  std::thread simulator_thread([&] { simulator_report = simulator.run(); });
  std::thread agent_thread([&] { agent_report = agent.run(); });
  simulator_thread.join();
  agent_thread.join();
  ASSERT_TRUE(agent_report.completed);
  EXPECT_TRUE(simulator_report.completed);
  EXPECT_EQ(runRecordToJson(agent.record(), false), runRecordToJson(expected, false));
}

// Every other geolocation strategy (mpc: LockstepGeolocationRecordEqualsInProcessMission; SPLAM's
// strategies, a step without a plan and a noise scale: DistributedLockstep in system_test.cc).
class LockstepGeolocation : public ::testing::TestWithParam<Strategy> {};

TEST_P(LockstepGeolocation, RecordEqualsInProcessMission) {
  GeolocationMissionConfig config = paperGeolocation(12);
  config.planner.strategy = GetParam();
  const MissionRecord expected = runGeolocationMission(config);
  const GeolocationRun run = runDistributed(config, true);
  ASSERT_TRUE(run.coordinator.completed);
  EXPECT_EQ(run.simulator.missing_commands, 0);
  EXPECT_EQ(runRecordToJson(run.record, false), runRecordToJson(expected, false));
}

INSTANTIATE_TEST_SUITE_P(InProcessRuntime, LockstepGeolocation,
                         ::testing::Values(Strategy::kGreedy, Strategy::kFixed, Strategy::kRandom),
                         [](const ::testing::TestParamInfo<Strategy>& info) {
                           std::string name = strategyName(info.param);
                           name[0] = static_cast<char>(std::toupper(name[0]));
                           return name;
                         });

}  // namespace
}  // namespace igmpc::runtime
