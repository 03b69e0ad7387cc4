// SPDX-License-Identifier: Apache-2.0
// Google Benchmark micro-benchmarks of the planner's inner pieces: the 3x3 eigenvalues of the
// min-eig objective, one node expansion (node by node and through the search tables), the
// branch-and-bound upper bound, building the tables, fusing contributions, a SPLAM expansion.
//
//   build/bin/igmpc_micro_benchmarks [--benchmark_repetitions=5 --benchmark_report_aggregates_only]

#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>
#include <random>
#include <vector>

#include "igmpc/bench/workloads.h"
#include "igmpc/core/symmetric_eigen3.h"
#include "igmpc/estimation/information_filter.h"
#include "igmpc/planning/exhaustive_tree_search.h"

#ifndef IGMPC_SCENARIO_DIRECTORY
#define IGMPC_SCENARIO_DIRECTORY "scenarios"
#endif

namespace igmpc::bench {
namespace {

/// Information-like matrices: a prior plus a few bearing/elevation observations.
std::vector<Eigen::Matrix3d> informationMatrices(int count) {
  std::mt19937_64 random(17);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Eigen::Matrix3d> matrices;
  for (int k = 0; k < count; ++k) {
    Eigen::Matrix3d matrix = Eigen::Vector3d(1.0 / 225.0, 1.0 / 225.0, 1.0 / 25.0).asDiagonal();
    for (int o = 0; o < 1 + k % 4; ++o) {
      Eigen::Matrix<double, 2, 3> H;
      for (int i = 0; i < 6; ++i) H(i) = 0.05 * normal(random);
      matrix += H.transpose() * H * 3283.0;
    }
    matrices.push_back(matrix);
  }
  return matrices;
}

void ClosedFormEigenvalues3(benchmark::State& state) {
  const std::vector<Eigen::Matrix3d> matrices = informationMatrices(64);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(symmetricEigenvalues3(matrices[k++ % matrices.size()]));
  }
}
BENCHMARK(ClosedFormEigenvalues3);

void IterativeEigenvalues3(benchmark::State& state) {
  const std::vector<Eigen::Matrix3d> matrices = informationMatrices(64);
  std::size_t k = 0;
  for (auto _ : state) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(matrices[k++ % matrices.size()],
                                                          Eigen::EigenvaluesOnly);
    benchmark::DoNotOptimize(solver.eigenvalues());
  }
}
BENCHMARK(IterativeEigenvalues3);

/// The paper's geolocation problem after `steps` closed-loop steps (targets in view).
const GeolocationPrediction& paperProblem() {
  static const GeolocationPrediction problem = [] {
    GeolocationWorkload workload(paperGeolocation(IGMPC_SCENARIO_DIRECTORY));
    TreeSearchOptions options;
    for (int k = 0; k < 25; ++k) {
      const GeolocationPrediction step = workload.problem();
      workload.advance(
          ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(step, Deadline::never()));
    }
    return workload.problem();
  }();
  return problem;
}

void ExpandNodeByNode(benchmark::State& state) {
  const GeolocationPrediction& problem = paperProblem();
  const std::vector<std::vector<double>> joints = {{0.0, 0.0}, {0.5236, -0.5236}, {-0.5236, 0.0}};
  GeolocationPrediction::Node child;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(problem.expand(problem.root(), joints[k++ % 3], 1, &child));
  }
}
BENCHMARK(ExpandNodeByNode);

void ExpandWithTables(benchmark::State& state) {
  const GeolocationPrediction& problem = paperProblem();
  const GeolocationPrediction::SearchTables tables = problem.searchTables(5, 1);
  GeolocationPrediction::Node child;
  int k = 0;
  for (auto _ : state) {
    const int sequences[2] = {k % 3, (k / 3) % 3};
    ++k;
    benchmark::DoNotOptimize(tables.expand(problem.root(), 0, sequences, &child));
  }
}
BENCHMARK(ExpandWithTables);

void UpperBound(benchmark::State& state) {
  const GeolocationPrediction& problem = paperProblem();
  const GeolocationPrediction::SearchTables tables = problem.searchTables(5, 1);
  std::vector<GeolocationPrediction::Node> children(9);
  for (int k = 0; k < 9; ++k) {
    const int sequences[2] = {k % 3, k / 3};
    tables.expand(problem.root(), 0, sequences, &children[k]);
  }
  int k = 0;
  for (auto _ : state) {
    const int sequences[2] = {k % 3, (k / 3) % 3};
    benchmark::DoNotOptimize(tables.upperBound(children[k % 9], 1, sequences));
    ++k;
  }
}
BENCHMARK(UpperBound);

void BuildSearchTables(benchmark::State& state) {
  const GeolocationPrediction& problem = paperProblem();
  for (auto _ : state) benchmark::DoNotOptimize(problem.searchTables(5, 1).valid());
}
BENCHMARK(BuildSearchTables)->Unit(benchmark::kMicrosecond);

void FuseContributions(benchmark::State& state) {
  GeolocationBelief belief;
  std::vector<InformationContribution> contributions;
  const std::vector<Eigen::Matrix3d> matrices = informationMatrices(6);
  for (int j = 0; j < 3; ++j) {
    TargetBelief target;
    target.id = TargetId(j);
    target.information = Eigen::Matrix3d::Identity() * 0.01;
    belief.insert(target);
    for (int i = 0; i < 2; ++i) {
      InformationContribution contribution;
      contribution.robot = RobotId(i);
      contribution.target = TargetId(j);
      contribution.information = matrices[2 * j + i];
      contribution.information_vector = Eigen::Vector3d::Constant(0.1 * (i + j));
      contributions.push_back(contribution);
    }
  }
  for (auto _ : state) benchmark::DoNotOptimize(InformationFilter::fuse(belief, contributions));
}
BENCHMARK(FuseContributions);

void PaperStepBranchAndBound(benchmark::State& state) {
  const GeolocationPrediction& problem = paperProblem();
  TreeSearchOptions options;
  options.threads = static_cast<int>(state.range(0));
  std::int64_t nodes = 0;
  for (auto _ : state) {
    nodes = ExhaustiveTreeSearch<GeolocationPrediction>(options)
                .solve(problem, Deadline::never())
                .nodes_expanded;
  }
  state.counters["nodes"] = static_cast<double>(nodes);
}
BENCHMARK(PaperStepBranchAndBound)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

void PaperStepTree(benchmark::State& state) {
  const GeolocationPrediction& problem = paperProblem();
  TreeSearchOptions options;
  options.branch_and_bound = false;
  options.threads = static_cast<int>(state.range(0));
  std::int64_t nodes = 0;
  for (auto _ : state) {
    nodes = ExhaustiveTreeSearch<GeolocationPrediction>(options)
                .solve(problem, Deadline::never())
                .nodes_expanded;
  }
  state.counters["nodes"] = static_cast<double>(nodes);
}
BENCHMARK(PaperStepTree)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

/// SPLAM with every feature of the paper's map mapped.
const SplamWorkload& mappedSplam() {
  static const SplamWorkload workload = [] {
    SplamWorkload splam(paperSplam(IGMPC_SCENARIO_DIRECTORY));
    splam.warmUp(20, 3, 2000);
    return splam;
  }();
  return workload;
}

void SplamExpand(benchmark::State& state) {
  const SplamPrediction problem = mappedSplam().problem();
  SplamPrediction::Node child;
  std::size_t k = 0;
  for (auto _ : state) {
    const UnicycleControl control = problem.options(0)[k++ % 3];
    benchmark::DoNotOptimize(problem.expand(problem.root(), std::span(&control, 1), 1, &child));
  }
  state.counters["rows"] = static_cast<double>(problem.root().covariance.rows());
}
BENCHMARK(SplamExpand);

}  // namespace
}  // namespace igmpc::bench

BENCHMARK_MAIN();
