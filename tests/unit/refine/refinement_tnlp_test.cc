// SPDX-License-Identifier: Apache-2.0
// The refiner's Ipopt adapter at a deadline: Ipopt itself solves, and a forwarding TNLP moves the
// deadline into the past at a chosen evaluation call, so what follows does not depend on the
// machine's speed.
#include <gtest/gtest.h>

#include <chrono>
#include <random>

#include "igmpc/refine/refinement_tnlp_internal.h"
#include "refinement_instances.h"

namespace igmpc {
namespace {

using internal::PlanJudge;
using internal::PlanScore;
using internal::RefinementTnlp;

/// Forwards every call to `inner`; before evaluation call number `trip` (0-based) it moves
/// `deadline`, which `inner` holds by reference, one second into the past, and it counts the
/// evaluation calls from that one on.
class TrippingTnlp final : public Ipopt::TNLP {
 public:
  TrippingTnlp(Ipopt::SmartPtr<Ipopt::TNLP> inner, Deadline* deadline, int trip)
      : inner_(std::move(inner)), deadline_(deadline), trip_(trip) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    return inner_->get_nlp_info(n, m, nnz_jac_g, nnz_h_lag, index_style);
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    return inner_->get_bounds_info(n, x_l, x_u, m, g_l, g_u);
  }
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_l, Ipopt::Number* z_u, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override {
    return inner_->get_starting_point(n, init_x, x, init_z, z_l, z_u, m, init_lambda, lambda);
  }
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& f) override {
    count();
    return inner_->eval_f(n, x, new_x, f);
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override {
    count();
    return inner_->eval_grad_f(n, x, new_x, grad_f);
  }
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override {
    count();
    return inner_->eval_g(n, x, new_x, m, g);
  }
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* i_row, Ipopt::Index* j_col,
                  Ipopt::Number* values) override {
    if (values != nullptr) count();  // the structure is asked for once, before any value
    return inner_->eval_jac_g(n, x, new_x, m, nele_jac, i_row, j_col, values);
  }
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_l, const Ipopt::Number* z_u, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override {
    inner_->finalize_solution(status, n, x, z_l, z_u, m, g, lambda, obj_value, ip_data, ip_cq);
  }
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr, Ipopt::Index ls,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override {
    return inner_->intermediate_callback(mode, iter, obj, inf_pr, inf_du, mu, d_norm,
                                         regularization, alpha_du, alpha_pr, ls, ip_data, ip_cq);
  }

  int calls() const { return calls_; }
  int callsFromTheTrip() const { return calls_ > trip_ ? calls_ - trip_ : 0; }

 private:
  void count() {
    if (calls_++ == trip_) deadline_->at = Clock::now() - std::chrono::seconds(1);
  }

  Ipopt::SmartPtr<Ipopt::TNLP> inner_;
  Deadline* deadline_;
  int trip_;
  int calls_ = 0;
};

struct Solve {
  Ipopt::ApplicationReturnStatus status;
  int calls = 0;
  int from_trip = 0;
  int late = 0;  ///< As the adapter counts them: calls begun after the deadline.
  bool out_of_time = false;
};

TEST(RefinementTnlp, AnEvaluationThatFindsTheDeadlinePassedEndsTheSolveAtOnce) {
  const testing::RefinementInstance instance = testing::randomRefinementInstance(2003, 5);
  const Objective objective(Measure::kMinEigenvalue, MatrixKind::kInformation);
  GeolocationPlannerConfig config = instance.config;
  config.settings.refine = false;
  const GeolocationPlanner planner(config);
  const GeolocationPrediction problem(config.uavs, instance.poses, instance.belief,
                                      planner.safeRegion(instance.belief), objective,
                                      config.step_seconds, config.arc_samples);
  std::mt19937_64 random(3);
  const Plan<double> seed =
      planner.plan(instance.poses, instance.belief, objective, random, Deadline::never()).plan;
  const PlanJudge judge(problem, 0.0);
  const PlanScore seed_score = judge.score(seed.controls).value_or(PlanScore());
  const GeolocationRefinementNlp nlp(problem, seed.controls);

  auto solve = [&](int trip) {
    Deadline deadline = Deadline::never();
    Ipopt::SmartPtr<RefinementTnlp> adapter =
        new RefinementTnlp(nlp, judge, deadline, seed_score, seed_score, Clock::duration::zero());
    Ipopt::SmartPtr<TrippingTnlp> tripping =
        new TrippingTnlp(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(adapter)), &deadline, trip);
    Ipopt::SmartPtr<Ipopt::IpoptApplication> application =
        internal::refinementApplication(IpoptRefinerOptions(), 1e6);
    Solve result;
    result.status = application->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tripping)));
    result.calls = tripping->calls();
    result.from_trip = tripping->callsFromTheTrip();
    result.late = adapter->lateCalls();
    result.out_of_time = adapter->outOfTime();
    return result;
  };
  const Solve whole = solve(1 << 30);
  ASSERT_FALSE(whole.out_of_time);
  ASSERT_GT(whole.calls, 40);
  for (int trip : {1, whole.calls / 4, whole.calls / 2, 3 * whole.calls / 4, whole.calls - 2}) {
    const Solve stopped = solve(trip);
    EXPECT_TRUE(stopped.out_of_time) << "trip " << trip;
    // Only the call that found the deadline passed: it threw and Ipopt returned.
    EXPECT_EQ(stopped.from_trip, 1) << "trip " << trip;
    EXPECT_EQ(stopped.late, 1) << "trip " << trip;
    EXPECT_EQ(stopped.status, Ipopt::NonIpopt_Exception_Thrown) << "trip " << trip;
  }
}

TEST(RefinementTnlp, FinalPointIsNotJudgedAfterTheDeadline) {
  // finalize_solution runs after a throw too; past the deadline it records the point and
  // judges nothing (a rollout would be time the caller does not have).
  const testing::RefinementInstance instance = testing::randomRefinementInstance(2005, 4);
  const Objective objective(Measure::kMinEigenvalue, MatrixKind::kInformation);
  const GeolocationPlanner planner(instance.config);
  const GeolocationPrediction problem(instance.config.uavs, instance.poses, instance.belief,
                                      planner.safeRegion(instance.belief), objective,
                                      instance.config.step_seconds, instance.config.arc_samples);
  std::vector<std::vector<double>> level(4, std::vector<double>(2, 0.0));
  const PlanJudge judge(problem, 0.0);
  const PlanScore worst;  // every feasible plan beats it
  const GeolocationRefinementNlp nlp(problem, level);
  Deadline passed;
  passed.at = Clock::now() - std::chrono::seconds(1);
  RefinementTnlp late(nlp, judge, passed, worst, worst, Clock::duration::zero());
  const Eigen::VectorXd x = nlp.seedPoint();
  late.finalize_solution(Ipopt::SUCCESS, nlp.variableCount(), x.data(), nullptr, nullptr, 0,
                         nullptr, nullptr, 0.0, nullptr, nullptr);
  EXPECT_EQ(late.finalPoint(), x);
  EXPECT_FALSE(late.improved());
  const Deadline never = Deadline::never();
  RefinementTnlp in_time(nlp, judge, never, worst, worst, Clock::duration::zero());
  in_time.finalize_solution(Ipopt::SUCCESS, nlp.variableCount(), x.data(), nullptr, nullptr, 0,
                            nullptr, nullptr, 0.0, nullptr, nullptr);
  const auto leaf = problem.rollout(level);
  EXPECT_EQ(in_time.improved(), leaf.has_value() && problem.viable(*leaf));
}

}  // namespace
}  // namespace igmpc
