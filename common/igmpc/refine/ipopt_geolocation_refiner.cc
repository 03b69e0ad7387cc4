#include "igmpc/refine/ipopt_geolocation_refiner.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>

#include "igmpc/core/error.h"
#include "igmpc/logging.h"

namespace igmpc {
namespace {

/// Ipopt's own limits for "no bound" (nlp_lower_bound_inf / nlp_upper_bound_inf are +-1e19).
constexpr double kIpoptInfinity = 1e20;
/// Below this many seconds left there is no point starting a solve.
constexpr double kMinimumSeconds = 1e-3;

/// Ipopt 3.11.9 is not thread-safe (two applications in two threads crash inside MUMPS).
std::mutex& ipoptMutex() {
  static std::mutex mutex;
  return mutex;
}

std::string statusName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "Unknown_Ipopt_Status";
}

double ipoptBound(double value) { return std::clamp(value, -kIpoptInfinity, kIpoptInfinity); }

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
    std::vector<TargetBelief> targets;
    for (int j = 0; j < problem.targetCount(); ++j) {
      TargetBelief target;
      target.id = TargetId(j);
      target.estimate = problem.estimates()[j];
      target.information = problem.root().information[j];
      targets.push_back(target);
    }
    narrowed_.emplace(std::move(uavs), problem.root().poses, GeolocationBelief(std::move(targets)),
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
class RefinementTnlp final : public Ipopt::TNLP {
 public:
  RefinementTnlp(const GeolocationRefinementNlp& nlp, const PlanJudge& judge,
                 const Deadline& deadline, const PlanScore& seed, const PlanScore& best)
      : nlp_(nlp), judge_(judge), deadline_(deadline), seed_(seed), best_(best) {}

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
    if (!update(n, x, new_x)) return false;
    obj_value = -x[nlp_.epigraphIndex()];
    return true;
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override {
    if (!update(n, x, new_x)) return false;
    std::fill(grad_f, grad_f + n, 0.0);
    grad_f[nlp_.epigraphIndex()] = -1.0;
    return true;
  }

  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override {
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
    final_point_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    update(n, x, true);
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    return !deadline_.passed();  // wall clock; max_cpu_time alone misses time spent waiting
  }

  const Eigen::VectorXd& finalPoint() const { return final_point_; }
  bool improved() const { return !best_controls_.empty(); }
  const std::vector<std::vector<double>>& bestControls() const { return best_controls_; }
  const PlanScore& bestScore() const { return best_; }
  int evaluations() const { return evaluations_; }

 private:
  /// Evaluates g and its Jacobian at a new x; false if that threw or gave a non-finite number.
  bool update(Ipopt::Index n, const Ipopt::Number* x, bool new_x) {
    const Eigen::Map<const Eigen::VectorXd> point(x, n);
    if (!new_x && evaluated_ && point == point_) return healthy_;
    point_ = point;
    evaluated_ = true;
    ++evaluations_;
    try {
      nlp_.evaluate(point_, &constraints_, &jacobian_);
      healthy_ = constraints_.allFinite() && jacobian_.allFinite();
      const std::vector<std::vector<double>> controls = nlp_.controls(point_);
      if (const auto score = judge_.score(controls);
          score && score->exact > seed_.exact && *score > best_) {
        best_ = *score;
        best_controls_ = controls;
      }
    } catch (const std::exception& error) {
      log()->warn("IpoptGeolocationRefiner: evaluation failed: {}", error.what());
      healthy_ = false;
    }
    return healthy_;
  }

  const GeolocationRefinementNlp& nlp_;
  const PlanJudge& judge_;
  const Deadline& deadline_;
  const PlanScore seed_;
  Eigen::VectorXd point_, final_point_;
  Eigen::VectorXd constraints_;
  Eigen::MatrixXd jacobian_;
  bool evaluated_ = false;
  bool healthy_ = false;
  int evaluations_ = 0;
  PlanScore best_;
  std::vector<std::vector<double>> best_controls_;
};

}  // namespace

std::string IpoptRefinerOptions::validate() const {
  if (const std::string error = nlp.validate(); !error.empty()) return "nlp." + error;
  for (std::size_t k = 0; k < continuation_softness.size(); ++k) {
    RefinementNlpSettings stage = nlp;
    stage.field_of_view_softness = continuation_softness[k];
    if (!stage.validate().empty()) {
      return "continuation_softness[" + std::to_string(k) + "] must be in (0, 0.5) rad";
    }
  }
  if (max_iterations < 1) return "max_iterations must be >= 1";
  if (!(max_seconds > 0.0)) return "max_seconds must be > 0";
  if (!(tolerance > 0.0 && tolerance < 1.0)) return "tolerance must be in (0, 1)";
  if (memory < 1) return "memory must be >= 1";
  if (!(bound_push > 0.0 && bound_push <= 0.5)) return "bound_push must be in (0, 0.5]";
  if (!(initial_barrier > 0.0)) return "initial_barrier must be > 0";
  if (mumps_memory_percent < 0) return "mumps_memory_percent must be >= 0";
  return "";
}

IpoptGeolocationRefiner::IpoptGeolocationRefiner()
    : IpoptGeolocationRefiner(IpoptRefinerOptions()) {}

IpoptGeolocationRefiner::IpoptGeolocationRefiner(const IpoptRefinerOptions& options)
    : options_(options) {
  if (const std::string error = options.validate(); !error.empty()) {
    throw InvalidArgument("IpoptRefinerOptions: " + error);
  }
}

RefinementOutcome IpoptGeolocationRefiner::refine(const GeolocationPrediction& problem,
                                                  const Plan<double>& seed,
                                                  const Deadline& deadline) {
  RefinementOutcome outcome;
  const Objective& objective = problem.objective();
  if (objective.measure() != Measure::kMinEigenvalue ||
      objective.kind() != MatrixKind::kInformation) {
    outcome.solver_status = "unsupported objective";
    return outcome;
  }
  if (seed.empty()) {
    outcome.solver_status = "empty seed";
    return outcome;
  }
  if (problem.targetCount() == 0) {
    outcome.solver_status = "no targets";
    return outcome;
  }
  const PlanJudge judge(problem, options_.nlp.field_of_view_margin);
  const PlanScore seed_score = judge.score(seed.controls).value_or(PlanScore());

  const std::lock_guard<std::mutex> lock(ipoptMutex());
  std::vector<std::vector<double>> start = seed.controls;
  PlanScore best_score = seed_score;
  std::vector<double> schedule{options_.nlp.field_of_view_softness};
  schedule.insert(schedule.end(), options_.continuation_softness.begin(),
                  options_.continuation_softness.end());
  std::string status = "deadline passed";
  for (double softness : schedule) {
    const double seconds = std::min(options_.max_seconds, deadline.secondsLeft());
    if (!(seconds > kMinimumSeconds)) break;
    RefinementNlpSettings settings = options_.nlp;
    settings.field_of_view_softness = softness;
    const GeolocationRefinementNlp nlp(problem, start, settings);
    Ipopt::SmartPtr<Ipopt::IpoptApplication> application = IpoptApplicationFactory();
    Ipopt::SmartPtr<Ipopt::OptionsList> ipopt_options = application->Options();
    ipopt_options->SetStringValue("option_file_name", "");
    ipopt_options->SetIntegerValue("print_level", 0);
    ipopt_options->SetStringValue("sb", "yes");
    ipopt_options->SetStringValue("linear_solver", "mumps");
    ipopt_options->SetStringValue("hessian_approximation", "limited-memory");
    ipopt_options->SetIntegerValue("limited_memory_max_history", options_.memory);
    ipopt_options->SetIntegerValue("max_iter", options_.max_iterations);
    ipopt_options->SetNumericValue("max_cpu_time", seconds);
    ipopt_options->SetNumericValue("tol", options_.tolerance);
    ipopt_options->SetNumericValue("bound_push", options_.bound_push);
    ipopt_options->SetNumericValue("bound_frac", options_.bound_push);
    ipopt_options->SetNumericValue("mu_init", options_.initial_barrier);
    ipopt_options->SetIntegerValue("mumps_mem_percent", options_.mumps_memory_percent);
    if (application->Initialize("") != Ipopt::Solve_Succeeded) {
      status = "Ipopt initialisation failed";
      break;
    }
    Ipopt::SmartPtr<RefinementTnlp> tnlp =
        new RefinementTnlp(nlp, judge, deadline, seed_score, best_score);
    status = statusName(application->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp))));
    if (Ipopt::SmartPtr<Ipopt::SolveStatistics> statistics = application->Statistics();
        IsValid(statistics)) {
      outcome.iterations += statistics->IterationCount();
    }
    if (options_.keep_best_iterate) {
      if (tnlp->improved()) {
        outcome.controls = tnlp->bestControls();
        best_score = tnlp->bestScore();
      }
    } else if (tnlp->finalPoint().size() == nlp.variableCount()) {
      const std::vector<std::vector<double>> controls = nlp.controls(tnlp->finalPoint());
      if (const auto score = judge.score(controls);
          score && score->exact > seed_score.exact && *score > best_score) {
        outcome.controls = controls;
        best_score = *score;
      }
    }
    if (outcome.controls) start = *outcome.controls;
    log()->debug(
        "IpoptGeolocationRefiner: softness {} rad: {} after {} evaluations, seed {:.6g} "
        "(narrowed cone {:.6g}), best {:.6g} ({:.6g})",
        softness, status, tnlp->evaluations(), seed_score.exact, seed_score.robust,
        best_score.exact, best_score.robust);
  }
  outcome.solver_status = status;
  if (!outcome.controls) outcome.solver_status += " (no improvement on the seed)";
  return outcome;
}

}  // namespace igmpc
