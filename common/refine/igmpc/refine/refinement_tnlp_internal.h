// SPDX-License-Identifier: Apache-2.0
#pragma once

// Internal to igmpc::refine (Drake's *_internal.h): Ipopt's view of the refinement NLP and the
// exact judge of its points, shared by ipopt_geolocation_refiner.cc and its tests. Never
// included by a public header, so no Ipopt header is public.

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <exception>
#include <limits>
#include <optional>
#include <vector>

#include "igmpc/core/error.h"
#include "igmpc/logging.h"
#include "igmpc/planning/geolocation_prediction.h"
#include "igmpc/planning/plan.h"
#include "igmpc/refine/geolocation_refinement_nlp.h"
#include "igmpc/refine/ipopt_geolocation_refiner.h"

namespace igmpc::internal {

/// Ipopt's own limits for "no bound" (nlp_lower_bound_inf / nlp_upper_bound_inf are +-1e19).
constexpr double kIpoptInfinity = 1e20;

/// Thrown out of an evaluation that finds the deadline passed. Ipopt 3.11.9 catches it in
/// OptimizeTNLP and returns at once (NonIpopt_Exception_Thrown, one call after the deadline).
/// Returning false instead does not stop it: from eval_f or eval_g it cuts the step back and
/// evaluates again (30 to 80 more calls and a restoration phase, up to 0.5 s on a 3000-variable
/// test problem), from eval_grad_f or eval_jac_g it ends only after the rest of the iteration;
/// intermediate_callback is called once per iteration (docs/refinement.md).
struct DeadlineReached {};

/// A solve stops when the time left is below this many times the longest stretch of Ipopt's own
/// work measured: on a shared machine one stretch can take twice as long as any before it.
constexpr double kStretchSafety = 2.0;

/// The stall rule's notion of progress of the smooth surrogate: Ipopt's objective (-s / c_s, of
/// order -1) at an iterate whose constraint violation is at most kFeasibleIterate, lower than
/// the best such so far by kSurrogateProgress (relative).
constexpr double kFeasibleIterate = 1e-6;
constexpr double kSurrogateProgress = 1e-3;

/// An Ipopt application set up as docs/refinement.md says (never reads ./ipopt.opt, prints
/// nothing), with `max_cpu_seconds` as its CPU limit; null if Ipopt would not initialise.
inline Ipopt::SmartPtr<Ipopt::IpoptApplication> refinementApplication(
    const IpoptRefinerOptions& options, double max_cpu_seconds) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> application = IpoptApplicationFactory();
  Ipopt::SmartPtr<Ipopt::OptionsList> ipopt_options = application->Options();
  ipopt_options->SetStringValue("option_file_name", "");
  ipopt_options->SetIntegerValue("print_level", 0);
  ipopt_options->SetStringValue("sb", "yes");
  ipopt_options->SetStringValue("linear_solver", "mumps");
  ipopt_options->SetStringValue("hessian_approximation", "limited-memory");
  ipopt_options->SetIntegerValue("limited_memory_max_history", options.memory);
  ipopt_options->SetIntegerValue("max_iter", options.max_iterations);
  ipopt_options->SetNumericValue("max_cpu_time", max_cpu_seconds);
  ipopt_options->SetNumericValue("tol", options.tolerance);
  ipopt_options->SetNumericValue("bound_push", options.bound_push);
  ipopt_options->SetNumericValue("bound_frac", options.bound_push);
  ipopt_options->SetStringValue("mu_strategy", options.barrier_strategy);
  ipopt_options->SetNumericValue("mu_init", options.initial_barrier);
  ipopt_options->SetIntegerValue("mumps_mem_percent", options.mumps_memory_percent);
  if (application->Initialize("") != Ipopt::Solve_Succeeded) return nullptr;
  return application;
}

inline double ipoptBound(double value) {
  return std::clamp(value, -kIpoptInfinity, kIpoptInfinity);
}

/// How a candidate plan ranks: first by its objective with every camera's cone narrowed by the
/// field-of-view margin (predicted observations that survive an estimate error), then by the
/// exact objective. Both are the exact objective when the margin is 0.
struct PlanScore {
  double robust = -std::numeric_limits<double>::infinity();
  double exact = -std::numeric_limits<double>::infinity();

  bool operator>(const PlanScore& other) const {
    return robust > other.robust || (robust == other.robust && exact > other.exact);
  }
};

/// Scores plans by the exact rollout (every hard constraint, and a viable end state).
class PlanJudge {
 public:
  PlanJudge(const GeolocationPrediction& problem, double margin) : problem_(problem) {
    if (margin <= 0.0) return;
    std::vector<PlanningUav> uavs = problem.uavs();
    for (PlanningUav& uav : uavs) {
      CameraParameters camera = uav.camera.parameters();
      if (!(camera.half_field_of_view - margin > 0.01)) {
        throw InvalidArgument(
            "RefinementNlpSettings: field_of_view_margin must leave every camera a half field of "
            "view above 0.01 rad");
      }
      camera.half_field_of_view -= margin;
      uav.camera = BearingElevationCamera(camera);
    }
    narrowed_.emplace(std::move(uavs), problem.root().poses, problem.rootBelief(),
                      problem.safeRegion(), problem.objective(), problem.stepSeconds(),
                      problem.arcSamples());
  }

  /// Nullopt if the plan breaks a hard constraint or ends where the UAVs cannot keep clear.
  std::optional<PlanScore> score(const std::vector<std::vector<double>>& controls) const {
    const auto node = problem_.rollout(controls);
    if (!node || !problem_.viable(*node)) return std::nullopt;
    PlanScore score;
    score.exact = problem_.score(*node);
    score.robust = score.exact;
    if (narrowed_) {
      const auto narrowed = narrowed_->rollout(controls);
      score.robust = narrowed ? narrowed_->score(*narrowed) : score.robust;
    }
    return score;
  }

 private:
  const GeolocationPrediction& problem_;
  std::optional<GeolocationPrediction> narrowed_;
};

/// Ipopt's view of GeolocationRefinementNlp. Caches g and its Jacobian per point (Ipopt asks
/// for both at the same x) and, on every new point, scores its projected controls with the exact
/// rollout to remember the best plan seen (PlanJudge) whose exact objective beats the seed's.
///
/// Deadline: every evaluation looks at the clock when it starts and, within the NLP, once per
/// UAV and step; one that finds the deadline passed throws DeadlineReached, which ends the solve
/// at once. Ipopt's own work between two calls (a factorisation, mostly) cannot be interrupted,
/// so a call also ends the solve when the time left is below kStretchSafety times the longest
/// such stretch measured so far: the next one could end late.
class RefinementTnlp final : public Ipopt::TNLP {
 public:
  /// `longest_gap`: the longest stretch of Ipopt's own work measured before (an earlier solve
  /// of the same refinement). `stall_iterations`: end the solve after that many iterations in a
  /// row without a better plan (0: never). `nlp`, `judge` and `deadline` are held by reference
  /// and must outlive the adapter.
  RefinementTnlp(const GeolocationRefinementNlp& nlp, const PlanJudge& judge,
                 const Deadline& deadline, const PlanScore& seed, const PlanScore& best,
                 Clock::duration longest_gap, int stall_iterations = 0)
      : nlp_(nlp),
        judge_(judge),
        deadline_(deadline),
        seed_(seed),
        stall_iterations_(stall_iterations),
        longest_gap_(longest_gap),
        best_(best) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = nlp_.variableCount();
    m = nlp_.constraintCount();
    nnz_jac_g = static_cast<Ipopt::Index>(nlp_.jacobianStructure().size());
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    for (Ipopt::Index v = 0; v < n; ++v) {
      x_l[v] = ipoptBound(nlp_.variableLower()(v));
      x_u[v] = ipoptBound(nlp_.variableUpper()(v));
    }
    for (Ipopt::Index row = 0; row < m; ++row) {
      g_l[row] = ipoptBound(nlp_.constraintLower()(row));
      g_u[row] = ipoptBound(nlp_.constraintUpper()(row));
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number*, Ipopt::Number*, Ipopt::Index, bool init_lambda,
                          Ipopt::Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    const Eigen::VectorXd start = nlp_.seedPoint();
    std::copy(start.data(), start.data() + n, x);
    return true;
  }

  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override {
    const Call call(*this);
    if (!update(n, x, new_x)) return false;
    obj_value = -x[nlp_.epigraphIndex()];
    return true;
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override {
    const Call call(*this);
    if (!update(n, x, new_x)) return false;
    std::fill(grad_f, grad_f + n, 0.0);
    grad_f[nlp_.epigraphIndex()] = -1.0;
    return true;
  }

  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override {
    const Call call(*this);
    if (!update(n, x, new_x)) return false;
    std::copy(constraints_.data(), constraints_.data() + m, g);
    return true;
  }

  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override {
    const auto& structure = nlp_.jacobianStructure();
    if (values == nullptr) {
      for (Ipopt::Index k = 0; k < nele_jac; ++k) {
        iRow[k] = structure[k].first;
        jCol[k] = structure[k].second;
      }
      return true;
    }
    const Call call(*this);
    if (!update(n, x, new_x)) return false;
    for (Ipopt::Index k = 0; k < nele_jac; ++k) {
      values[k] = jacobian_(structure[k].first, structure[k].second);
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    // Ipopt calls this after a solve ended by DeadlineReached too: judge the point only in time
    // (it was evaluated already; judging it is one rollout).
    final_point_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    if (!deadline_.passed()) judge(final_point_);
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iteration, Ipopt::Number objective,
                             Ipopt::Number primal_infeasibility, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    // Once per iteration; stopping here is as prompt as a throw (User_Requested_Stop).
    recordGap(Clock::now());
    last_call_ = Clock::now();
    iteration_ = iteration;
    if (checkTime()) return false;
    // Progress of the smooth surrogate at a feasible iterate counts too: on a plateau of the
    // true objective (a target no option sees yet) only the surrogate's slope leads anywhere.
    if (primal_infeasibility <= kFeasibleIterate &&
        objective < best_surrogate_ - kSurrogateProgress * std::max(1.0, -best_surrogate_)) {
      best_surrogate_ = objective;
      better_iteration_ = iteration_;
    }
    stalled_ = stall_iterations_ > 0 && iteration_ - better_iteration_ >= stall_iterations_;
    return !stalled_;
  }

  const Eigen::VectorXd& finalPoint() const { return final_point_; }
  bool improved() const { return !best_controls_.empty(); }
  const std::vector<std::vector<double>>& bestControls() const { return best_controls_; }
  const PlanScore& bestScore() const { return best_; }
  /// Points evaluated (new x), calls of the evaluation functions, and those calls that began
  /// after the deadline had passed.
  int points() const { return points_; }
  int calls() const { return calls_; }
  int lateCalls() const { return late_calls_; }
  /// True if the deadline (or the time it leaves) ended the solve.
  bool outOfTime() const { return out_of_time_; }
  /// True if the stall rule ended the solve: stall_iterations iterations without a better plan.
  bool stalled() const { return stalled_; }
  Clock::duration longestGap() const { return longest_gap_; }

 private:
  /// Brackets one evaluation call: counts it, measures Ipopt's work since the last call and
  /// throws DeadlineReached if the deadline has passed or is nearer than that work takes.
  class Call {
   public:
    explicit Call(RefinementTnlp& tnlp) : tnlp_(tnlp) {
      ++tnlp_.calls_;
      if (tnlp_.deadline_.passed()) ++tnlp_.late_calls_;
      tnlp_.recordGap(Clock::now());
      if (tnlp_.checkTime()) throw DeadlineReached{};
    }
    ~Call() { tnlp_.last_call_ = Clock::now(); }
    Call(const Call&) = delete;
    Call& operator=(const Call&) = delete;

   private:
    RefinementTnlp& tnlp_;
  };

  void recordGap(Clock::time_point now) {
    if (last_call_ != Clock::time_point()) longest_gap_ = std::max(longest_gap_, now - last_call_);
  }
  /// True (and remembered) if the deadline has passed or the time left is below kStretchSafety
  /// times the longest stretch of Ipopt's own work seen.
  bool checkTime() {
    out_of_time_ = out_of_time_ || deadline_.passed() ||
                   deadline_.secondsLeft() <=
                       kStretchSafety * std::chrono::duration<double>(longest_gap_).count();
    return out_of_time_;
  }

  /// Evaluates g and its Jacobian at a new x; false if that threw or gave a non-finite number.
  /// Throws DeadlineReached if the deadline passed during the evaluation.
  bool update(Ipopt::Index n, const Ipopt::Number* x, bool new_x) {
    const Eigen::Map<const Eigen::VectorXd> point(x, n);
    if (!new_x && evaluated_ && point == point_) return healthy_;
    point_ = point;
    evaluated_ = false;
    ++points_;
    bool finished = true;
    try {
      finished = nlp_.evaluate(point_, &constraints_, &jacobian_, deadline_);
      healthy_ = finished && constraints_.allFinite() && jacobian_.allFinite();
      if (healthy_) judge(point_);
    } catch (const std::exception& error) {
      log()->warn("IpoptGeolocationRefiner: evaluation failed: {}", error.what());
      healthy_ = false;
    }
    if (!finished) {
      out_of_time_ = true;
      throw DeadlineReached{};
    }
    evaluated_ = true;
    return healthy_;
  }

  /// Scores the projected controls of `point` by the exact rollout; keeps them if best so far.
  void judge(const Eigen::VectorXd& point) {
    const std::vector<std::vector<double>> controls = nlp_.controls(point);
    if (const auto score = judge_.score(controls);
        score && score->exact > seed_.exact && *score > best_) {
      best_ = *score;
      best_controls_ = controls;
      better_iteration_ = iteration_;
    }
  }

  const GeolocationRefinementNlp& nlp_;
  const PlanJudge& judge_;
  const Deadline& deadline_;
  const PlanScore seed_;
  const int stall_iterations_;
  int iteration_ = 0;         ///< Ipopt's iteration count at the last intermediate callback.
  int better_iteration_ = 0;  ///< The last iteration that improved the best plan or surrogate.
  /// The lowest objective of Ipopt (-s / c_s) at a feasible iterate so far.
  double best_surrogate_ = std::numeric_limits<double>::infinity();
  bool stalled_ = false;
  Eigen::VectorXd point_, final_point_;
  Eigen::VectorXd constraints_;
  Eigen::MatrixXd jacobian_;
  bool evaluated_ = false;
  bool healthy_ = false;
  int points_ = 0;
  int calls_ = 0;
  int late_calls_ = 0;
  bool out_of_time_ = false;
  Clock::time_point last_call_;  ///< When the last call returned (epoch: none yet).
  Clock::duration longest_gap_;
  PlanScore best_;
  std::vector<std::vector<double>> best_controls_;
};

}  // namespace igmpc::internal
