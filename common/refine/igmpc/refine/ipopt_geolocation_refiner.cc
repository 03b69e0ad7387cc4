// SPDX-License-Identifier: Apache-2.0
#include "igmpc/refine/ipopt_geolocation_refiner.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <string>

#include "igmpc/core/error.h"
#include "igmpc/logging.h"
#include "igmpc/refine/observation_reach.h"
#include "igmpc/refine/refinement_tnlp_internal.h"

namespace igmpc {
namespace {

using internal::DeadlineReached;
using internal::PlanJudge;
using internal::PlanScore;
using internal::RefinementTnlp;

/// Below this many seconds left there is no point starting a solve.
constexpr double kMinimumSeconds = 1e-3;
/// Kept in hand at the deadline besides twice the measured cost of judging a plan (the caller
/// checks the result the same way): the scheduler can take a few milliseconds from a thread.
constexpr double kSchedulerMargin = 1e-3;
/// NLPs from this many Jacobian entries on teach the refiner what Ipopt's set-up costs per entry
/// (smaller ones are dominated by fixed costs and the scheduler).
constexpr double kSetupModelEntries = 1e4;
/// How often a refinement waiting for another's Ipopt solve looks at its deadline.
constexpr std::chrono::milliseconds kLockPoll{1};

/// Ipopt 3.11.9 is not thread-safe (two applications in two threads crash inside MUMPS).
std::timed_mutex& ipoptMutex() {
  static std::timed_mutex mutex;
  return mutex;
}

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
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
  if (barrier_strategy != "monotone" && barrier_strategy != "adaptive") {
    return "barrier_strategy must be \"monotone\" or \"adaptive\"";
  }
  if (!(initial_barrier > 0.0)) return "initial_barrier must be > 0";
  if (stall_iterations < 0) return "stall_iterations must be >= 0";
  if (mumps_memory_percent < 0) return "mumps_memory_percent must be >= 0";
  if (!(max_jacobian_entries >= 1.0)) return "max_jacobian_entries must be >= 1";
  if (!(setup_seconds_per_jacobian_entry >= 0.0 &&
        std::isfinite(setup_seconds_per_jacobian_entry))) {
    return "setup_seconds_per_jacobian_entry must be finite and >= 0";
  }
  return "";
}

IpoptGeolocationRefiner::IpoptGeolocationRefiner()
    : IpoptGeolocationRefiner(IpoptRefinerOptions()) {}

IpoptGeolocationRefiner::IpoptGeolocationRefiner(const IpoptRefinerOptions& options)
    : options_(options), setup_seconds_per_entry_(options.setup_seconds_per_jacobian_entry) {
  if (const std::string error = options.validate(); !error.empty()) {
    throw InvalidArgument("IpoptRefinerOptions: " + error);
  }
}

RefinementOutcome IpoptGeolocationRefiner::refine(const GeolocationPrediction& problem,
                                                  const Plan<double>& seed,
                                                  const Deadline& deadline) {
  RefinementOutcome outcome;
  outcome.status = RefinementStatus::kUnsupported;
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
  // Every phase below ends by the deadline.
  outcome.status = RefinementStatus::kDeadline;
  if (deadline.passed()) {
    outcome.solver_status = "deadline passed";
    return outcome;
  }
  const Clock::time_point judging = Clock::now();
  const PlanJudge judge(problem, options_.nlp.field_of_view_margin);
  const PlanScore seed_score = judge.score(seed.controls).value_or(PlanScore());
  const double judge_seconds = secondsSince(judging);
  if (noPlanCanExceed(problem, seed.horizonSteps(), seed_score.exact)) {
    outcome.status = RefinementStatus::kSkipped;
    outcome.solver_status =
        "skipped: a target that bounds the objective is out of reach within the horizon";
    log()->debug("IpoptGeolocationRefiner: {} ({} steps, seed {:.6g})", outcome.solver_status,
                 seed.horizonSteps(), seed_score.exact);
    return outcome;
  }
  // The caller rolls the result out once more: keep twice what judging the seed cost in hand.
  const Deadline solves = deadline.earlier(2.0 * judge_seconds + kSchedulerMargin);

  std::unique_lock<std::timed_mutex> lock(ipoptMutex(), std::defer_lock);
  while (!lock.try_lock_for(kLockPoll)) {
    if (solves.passed()) {
      outcome.solver_status = "deadline passed waiting for another refinement";
      return outcome;
    }
  }
  std::vector<std::vector<double>> start = seed.controls;
  PlanScore best_score = seed_score;
  std::vector<double> schedule{options_.nlp.field_of_view_softness};
  schedule.insert(schedule.end(), options_.continuation_softness.begin(),
                  options_.continuation_softness.end());
  std::string status = "deadline passed";
  bool out_of_time = false;
  bool skipped = false;
  Clock::duration longest_gap = Clock::duration::zero();  ///< Of Ipopt's own work, so far.
  for (double softness : schedule) {
    const double seconds = std::min(options_.max_seconds, solves.secondsLeft());
    if (!(solves.secondsLeft() >
          std::max(kMinimumSeconds, internal::kStretchSafety *
                                        std::chrono::duration<double>(longest_gap).count()))) {
      out_of_time = true;
      break;
    }
    RefinementNlpSettings settings = options_.nlp;
    settings.field_of_view_softness = softness;
    const std::optional<GeolocationRefinementNlp> nlp =
        GeolocationRefinementNlp::create(problem, start, settings, solves);
    if (!nlp) {
      status = "deadline passed while setting up the NLP";
      out_of_time = true;
      break;
    }
    const double entries = static_cast<double>(nlp->jacobianStructure().size());
    if (entries > options_.max_jacobian_entries) {
      status = "skipped: the NLP has " + std::to_string(nlp->jacobianStructure().size()) +
               " Jacobian entries, more than max_jacobian_entries";
      skipped = true;
      break;
    }
    // Ipopt's set-up of a solve (the first factorisation, mostly) cannot be interrupted: start
    // only if it ends in time.
    const double setup_seconds = setup_seconds_per_entry_ * entries;
    if (!(setup_seconds < solves.secondsLeft())) {
      status = "deadline: the solve's set-up (" + std::to_string(std::lround(1e3 * setup_seconds)) +
               " ms expected) would end after it";
      out_of_time = true;
      break;
    }
    Ipopt::SmartPtr<Ipopt::IpoptApplication> application =
        internal::refinementApplication(options_, seconds);
    if (!IsValid(application)) {
      status = "Ipopt initialisation failed";
      outcome.status = RefinementStatus::kFailed;
      break;
    }
    Ipopt::SmartPtr<RefinementTnlp> tnlp = new RefinementTnlp(
        *nlp, judge, solves, seed_score, best_score, longest_gap, options_.stall_iterations);
    const Ipopt::ApplicationReturnStatus returned =
        application->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
    status = tnlp->stalled() ? "stalled: no better plan in " +
                                   std::to_string(options_.stall_iterations) + " iterations"
                             : statusName(returned);
    longest_gap = tnlp->longestGap();
    if (entries >= kSetupModelEntries) {
      setup_seconds_per_entry_ = std::max(
          setup_seconds_per_entry_, std::chrono::duration<double>(longest_gap).count() / entries);
    }
    outcome.evaluations += tnlp->calls();
    outcome.late_evaluations += tnlp->lateCalls();
    // Ipopt's CPU limit is the deadline's when that is nearer than max_seconds.
    if (tnlp->outOfTime() ||
        (returned == Ipopt::Maximum_CpuTime_Exceeded && seconds < options_.max_seconds)) {
      out_of_time = true;
      status = "deadline passed after " + std::to_string(tnlp->calls()) + " calls (" + status + ")";
    }
    if (Ipopt::SmartPtr<Ipopt::SolveStatistics> statistics = application->Statistics();
        IsValid(statistics)) {
      outcome.iterations += statistics->IterationCount();
    }
    if (options_.keep_best_iterate) {
      if (tnlp->improved()) {
        outcome.controls = tnlp->bestControls();
        best_score = tnlp->bestScore();
      }
    } else if (!out_of_time && tnlp->finalPoint().size() == nlp->variableCount()) {
      const std::vector<std::vector<double>> controls = nlp->controls(tnlp->finalPoint());
      if (const auto score = judge.score(controls);
          score && score->exact > seed_score.exact && *score > best_score) {
        outcome.controls = controls;
        best_score = *score;
      }
    }
    if (outcome.controls) start = *outcome.controls;
    log()->debug(
        "IpoptGeolocationRefiner: softness {} rad: {} after {} points ({} Jacobian entries, "
        "longest stretch of Ipopt's own {:.1f} ms), seed {:.6g} (narrowed cone {:.6g}), best "
        "{:.6g} ({:.6g})",
        softness, status, tnlp->points(), nlp->jacobianStructure().size(),
        1e3 * std::chrono::duration<double>(longest_gap).count(), seed_score.exact,
        seed_score.robust, best_score.exact, best_score.robust);
    if (out_of_time) break;
  }
  outcome.solver_status = status;
  if (out_of_time) {
    outcome.status = RefinementStatus::kDeadline;
  } else if (skipped && !outcome.controls) {
    outcome.status = RefinementStatus::kSkipped;
  } else if (outcome.status != RefinementStatus::kFailed) {
    outcome.status =
        outcome.controls ? RefinementStatus::kImproved : RefinementStatus::kNoImprovement;
  }
  if (!outcome.controls) outcome.solver_status += " (no improvement on the seed)";
  log()->debug("IpoptGeolocationRefiner: {} [{}] ({} steps, {} calls, {} after the deadline)",
               outcome.solver_status, refinementStatusName(outcome.status), seed.horizonSteps(),
               outcome.evaluations, outcome.late_evaluations);
  return outcome;
}

}  // namespace igmpc
