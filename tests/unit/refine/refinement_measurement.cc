// SPDX-License-Identifier: Apache-2.0
// Measures the Ipopt refinement (docs/refinement.md): solve time per refinement, how often the
// refined plan is accepted and by how much it beats its EETS seed, over seeded random instances
// and, when a scenario file is given and the scenario loader is built, over a whole mission.
//
//   igmpc_refine_measure [instances=50] [scenario.textproto [mission_seeds=0]]
//   igmpc_refine_measure speed [instances=150] [scenario.textproto [mission_seeds=5 [label]]]
//
// The second form compares the options that trade gain for time (docs/refinement.md, "Speed"):
// the barrier strategy and the stall rule, on the random instances and, per variant, on whole
// missions of seeds 1..S (final objective and refinement time per step); `label` keeps only the
// variants whose label contains it.
//
// Not a test: it asserts nothing and prints a table to stdout.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <variant>
#include <vector>

#include "igmpc/refine/ipopt_geolocation_refiner.h"
#include "refinement_instances.h"
#ifdef IGMPC_REFINE_MEASURE_SCENARIO
#include "igmpc/scenario/scenario.h"
#endif

namespace {

using igmpc::Clock;

double threadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

/// Wraps a refiner and records, per call, the wall time and the seed's and the refined plan's
/// true objective (the planner's acceptance test).
class RecordingRefiner final : public igmpc::GeolocationRefiner {
 public:
  explicit RecordingRefiner(igmpc::GeolocationRefiner* inner) : inner_(inner) {}

  igmpc::RefinementOutcome refine(const igmpc::GeolocationPrediction& problem,
                                  const igmpc::Plan<double>& seed,
                                  const igmpc::Deadline& deadline) override {
    const auto start = Clock::now();
    const double cpu_start = threadCpuSeconds();
    igmpc::RefinementOutcome outcome = inner_->refine(problem, seed, deadline);
    cpu_seconds.push_back(threadCpuSeconds() - cpu_start);
    seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    iterations.push_back(outcome.iterations);
    double refined = seed.score;
    if (outcome.controls) {
      // The planner's acceptance test.
      const auto node = problem.rollout(*outcome.controls);
      if (node && problem.viable(*node)) refined = std::max(refined, problem.score(*node));
    }
    seed_scores.push_back(seed.score);
    refined_scores.push_back(refined);
    return outcome;
  }

  std::vector<double> seconds, cpu_seconds;
  std::vector<int> iterations;
  std::vector<double> seed_scores, refined_scores;

 private:
  igmpc::GeolocationRefiner* inner_;
};

/// Counts the observations the executed plan's first step predicts (estimates held), to compare
/// with the observations the simulator then makes. Wraps `inner` (none: the EETS plan is kept).
class FirstStepCounter final : public igmpc::GeolocationRefiner {
 public:
  explicit FirstStepCounter(igmpc::GeolocationRefiner* inner) : inner_(inner) {}

  igmpc::RefinementOutcome refine(const igmpc::GeolocationPrediction& problem,
                                  const igmpc::Plan<double>& seed,
                                  const igmpc::Deadline& deadline) override {
    igmpc::RefinementOutcome outcome;
    if (inner_ != nullptr) outcome = inner_->refine(problem, seed, deadline);
    std::vector<double> first = seed.controls.front();
    if (outcome.controls) {  // the planner's acceptance test
      const auto node = problem.rollout(*outcome.controls);
      if (node && problem.viable(*node) && problem.score(*node) >= seed.score) {
        first = outcome.controls->front();
      }
    }
    if (const auto node = problem.rollout({first})) predicted += node->observations;
    return outcome;
  }

  int predicted = 0;

 private:
  igmpc::GeolocationRefiner* inner_;
};

double mean(const std::vector<double>& values) {
  double total = 0.0;
  for (double value : values) total += value;
  return values.empty() ? 0.0 : total / static_cast<double>(values.size());
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(q * static_cast<double>(values.size() - 1))];
}

void summarise(const char* label, const RecordingRefiner& recorder) {
  int improved = 0;
  std::vector<double> relative;
  double log_ratio = 0.0;
  int positive = 0;
  for (std::size_t k = 0; k < recorder.seconds.size(); ++k) {
    if (recorder.seed_scores[k] > 0.0) {
      log_ratio += std::log(recorder.refined_scores[k] / recorder.seed_scores[k]);
      ++positive;
    }
    const double gain = recorder.refined_scores[k] - recorder.seed_scores[k];
    if (gain > 0.0) {
      ++improved;
      relative.push_back(gain / std::max(std::abs(recorder.seed_scores[k]), 1e-12));
    }
  }
  std::vector<double> iterations(recorder.iterations.begin(), recorder.iterations.end());
  const std::size_t count = recorder.seconds.size();
  std::printf(
      "%-28s refinements %4zu: CPU mean %6.1f ms (p50 %6.1f, p95 %6.1f, max %6.1f); "
      "wall mean %6.1f ms; Ipopt iterations mean %5.1f\n",
      label, count, 1e3 * mean(recorder.cpu_seconds), 1e3 * quantile(recorder.cpu_seconds, 0.5),
      1e3 * quantile(recorder.cpu_seconds, 0.95), 1e3 * quantile(recorder.cpu_seconds, 1.0),
      1e3 * mean(recorder.seconds), mean(iterations));
  std::printf(
      "%-28s accepted (strictly better) %4d / %4zu = %5.1f%%; gain when accepted: "
      "median %+.2f%%, mean %+.2f%%, max %+.2f%%; mean gain over all tried %+.2f%%\n",
      "", improved, count, count == 0 ? 0.0 : 100.0 * improved / count,
      100.0 * quantile(relative, 0.5), 100.0 * mean(relative), 100.0 * quantile(relative, 1.0),
      count == 0 ? 0.0 : 100.0 * mean(relative) * improved / count);
  std::printf("%-28s geometric mean of refined / seed over all tried: %.4f\n", "",
              positive == 0 ? 1.0 : std::exp(log_ratio / positive));
}

void randomInstances(int count, const igmpc::IpoptRefinerOptions& options, const char* label) {
  igmpc::IpoptGeolocationRefiner refiner(options);
  RecordingRefiner recorder(&refiner);
  const igmpc::Objective objective(igmpc::Measure::kMinEigenvalue, igmpc::MatrixKind::kInformation);
  for (int k = 0; k < count; ++k) {
    const int horizon = 3 + k % 3;
    const igmpc::testing::RefinementInstance instance =
        igmpc::testing::randomRefinementInstance(1000 + k, horizon);
    const igmpc::GeolocationPlanner planner(instance.config, &recorder);
    std::mt19937_64 random(k);
    planner.plan(instance.poses, instance.belief, objective, random, igmpc::Deadline::never());
  }
  summarise(label, recorder);
}

}  // namespace

namespace {

struct SpeedVariant {
  const char* label;
  const char* barrier_strategy;
  int stall_iterations;

  igmpc::IpoptRefinerOptions options() const {
    igmpc::IpoptRefinerOptions options;
    options.barrier_strategy = barrier_strategy;
    options.stall_iterations = stall_iterations;
    return options;
  }
};

constexpr SpeedVariant kSpeedVariants[] = {
    {"default (adaptive, no stall)", "adaptive", 0},
    {"monotone", "monotone", 0},
    {"stall 6", "adaptive", 6},
    {"stall 8", "adaptive", 8},
    {"stall 12", "adaptive", 12},
    {"monotone, stall 8", "monotone", 8},
};

/// The `speed` form of the tool.
int measureSpeed(int argc, char** argv) {
  const int count = argc > 2 ? std::atoi(argv[2]) : 150;
  std::printf("Random instances (2 UAVs, 3 targets, N = 3..5, seeds 1000..%d)\n", 1000 + count - 1);
  const std::string only = argc > 5 ? argv[5] : "";
  for (const SpeedVariant& speed : kSpeedVariants) {
    if (std::string(speed.label).find(only) == std::string::npos) continue;
    randomInstances(count, speed.options(), speed.label);
  }
#ifdef IGMPC_REFINE_MEASURE_SCENARIO
  if (argc > 3) {
    const int seeds = argc > 4 ? std::atoi(argv[4]) : 5;
    const igmpc::Scenario scenario = igmpc::loadScenario(argv[3]);
    const auto base = std::get<igmpc::GeolocationMissionConfig>(scenario.mission);
    std::printf(
        "\nMission %s as shipped (%d steps), seeds 1..%d: final %s per seed; median CPU "
        "per refinement and median planning wall time per step\n",
        argv[3], base.steps, seeds, "min eig");
    for (const SpeedVariant& speed : kSpeedVariants) {
      if (std::string(speed.label).find(only) == std::string::npos) continue;
      const igmpc::IpoptRefinerOptions options = speed.options();
      std::printf("%-28s", speed.label);
      double log_total = 0.0;
      std::vector<double> cpu, wall;
      for (int seed = 1; seed <= seeds; ++seed) {
        auto config = base;
        config.seed = static_cast<std::uint64_t>(seed);
        config.planner.strategy = igmpc::Strategy::kMpc;
        config.planner.refine = true;
        igmpc::IpoptGeolocationRefiner refiner(options);
        RecordingRefiner recorder(&refiner);
        const igmpc::MissionRecord record = igmpc::runGeolocationMission(config, &recorder);
        std::printf(" %.4f", record.final_objective_value);
        log_total += std::log(record.final_objective_value);
        cpu.insert(cpu.end(), recorder.cpu_seconds.begin(), recorder.cpu_seconds.end());
        wall.insert(wall.end(), record.planning_seconds.begin(), record.planning_seconds.end());
      }
      std::printf(" | geometric mean %.4f | refinement CPU p50 %.1f ms | step wall p50 %.1f ms\n",
                  std::exp(log_total / seeds), 1e3 * quantile(cpu, 0.5), 1e3 * quantile(wall, 0.5));
      std::fflush(stdout);
    }
  }
#endif
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "speed") return measureSpeed(argc, argv);
  const int count = argc > 1 ? std::atoi(argv[1]) : 50;
  const igmpc::IpoptRefinerOptions options;
  std::printf("Random instances (2 UAVs, 3 targets, N = 3..5, seeds 1000..%d)\n", 1000 + count - 1);
  randomInstances(count, options, "default");
  igmpc::IpoptRefinerOptions variant = options;
  variant.keep_best_iterate = false;
  randomInstances(count, variant, "Ipopt's last point only");
  variant = options;
  variant.continuation_softness.clear();
  randomInstances(count, variant, "one solve (softness 0.1)");
  for (double softness : {0.01, 0.03, 0.3}) {
    variant.nlp.field_of_view_softness = softness;
    const std::string label = "one solve (softness " + std::to_string(softness).substr(0, 4) + ")";
    randomInstances(count, variant, label.c_str());
  }
  variant = options;
  variant.nlp.field_of_view_margin = 0.1;
  randomInstances(count, variant, "margin 0.1 rad");
  variant = options;
  variant.continuation_softness = {0.1, 0.03};
  variant.nlp.field_of_view_softness = 0.3;
  randomInstances(count, variant, "softness 0.3, 0.1, 0.03");
#ifdef IGMPC_REFINE_MEASURE_SCENARIO
  if (argc > 2) {
    const igmpc::Scenario scenario = igmpc::loadScenario(argv[2]);
    auto config = std::get<igmpc::GeolocationMissionConfig>(scenario.mission);
    config.planner.strategy = igmpc::Strategy::kMpc;
    config.planner.refine = false;
    const igmpc::MissionRecord plain = igmpc::runGeolocationMission(config);
    config.planner.refine = true;
    igmpc::IpoptGeolocationRefiner refiner(options);
    RecordingRefiner recorder(&refiner);
    const igmpc::MissionRecord refined = igmpc::runGeolocationMission(config, &recorder);
    std::printf("\nMission %s as shipped (%d steps, N = %d, up to %d doublings, seed %llu)\n",
                argv[2], config.steps, config.planner.horizon, config.planner.max_doublings,
                static_cast<unsigned long long>(config.seed));
    summarise("per planning step", recorder);
    std::printf(
        "final %s: without refinement %.6g (%zu observations), with refinement %.6g "
        "(%zu observations)\n",
        plain.final_objective_name.c_str(), plain.final_objective_value, plain.observations.size(),
        refined.final_objective_value, refined.observations.size());
    std::printf(
        "planning wall time per step: without %.1f ms, with %.1f ms; constraint "
        "violations %d\n",
        1e3 * mean(plain.planning_seconds), 1e3 * mean(refined.planning_seconds),
        refined.constraint_violations);
  }
  // Mission seeds 1..S with at most one horizon doubling (to keep the sweep short): the final
  // objective with and without refinement, for field-of-view margins 0 and 0.1 rad.
  const int seeds = argc > 3 ? std::atoi(argv[3]) : 0;
  if (argc > 2 && seeds > 0) {
    const igmpc::Scenario scenario = igmpc::loadScenario(argv[2]);
    const auto base = std::get<igmpc::GeolocationMissionConfig>(scenario.mission);
    std::printf("\nMission %s, seeds 1..%d, at most 1 doubling\n", argv[2], seeds);
    for (double margin : {0.0, 0.1}) {
      double plain_total = 0.0, refined_total = 0.0;
      std::size_t plain_observations = 0, refined_observations = 0;
      int plain_predicted = 0, refined_predicted = 0;
      int better = 0, worse = 0;
      for (int seed = 1; seed <= seeds; ++seed) {
        auto config = base;
        config.seed = static_cast<std::uint64_t>(seed);
        config.planner.strategy = igmpc::Strategy::kMpc;
        config.planner.max_doublings = std::min(config.planner.max_doublings, 1);
        config.planner.refine = true;
        FirstStepCounter plain_counter(nullptr);  // never refines: the EETS plans are flown
        const igmpc::MissionRecord plain = igmpc::runGeolocationMission(config, &plain_counter);
        igmpc::IpoptRefinerOptions variant = options;
        variant.nlp.field_of_view_margin = margin;
        igmpc::IpoptGeolocationRefiner refiner(variant);
        FirstStepCounter refined_counter(&refiner);
        const igmpc::MissionRecord refined = igmpc::runGeolocationMission(config, &refined_counter);
        plain_predicted += plain_counter.predicted;
        refined_predicted += refined_counter.predicted;
        plain_total += plain.final_objective_value;
        refined_total += refined.final_objective_value;
        plain_observations += plain.observations.size();
        refined_observations += refined.observations.size();
        better += refined.final_objective_value > plain.final_objective_value ? 1 : 0;
        worse += refined.final_objective_value < plain.final_objective_value ? 1 : 0;
      }
      std::printf(
          "margin %.2f rad: mean final objective without %.5f, with %.5f; refinement "
          "better in %d, worse in %d of %d\n"
          "                 observations made %zu vs %zu; predicted by the first step of "
          "the flown plans %d vs %d\n",
          margin, plain_total / seeds, refined_total / seeds, better, worse, seeds,
          plain_observations, refined_observations, plain_predicted, refined_predicted);
    }
  }
#endif
  return 0;
}
