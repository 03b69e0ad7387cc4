// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <vector>

#include "igmpc/planning/plan_refiner.h"
#include "igmpc/refine/geolocation_refinement_nlp.h"

namespace igmpc {

/// Settings of the Ipopt refinement. Defaults are what docs/refinement.md measured.
struct IpoptRefinerOptions {
  RefinementNlpSettings nlp;  ///< Smoothing and clearances of the NLP.
  int max_iterations = 40;    ///< Ipopt's max_iter, per solve (stage).
  /// Upper bound [s] on one solve's CPU time (Ipopt's max_cpu_time, reproducible on a loaded
  /// machine where a wall-clock bound is not); the deadline bounds the wall time.
  double max_seconds = 5.0;
  double tolerance = 1e-6;  ///< Ipopt's (scaled) convergence tolerance `tol`.
  int memory = 6;  ///< Pairs kept by the limited-memory quasi-Newton Hessian approximation.
  /// Ipopt's bound_push and bound_frac: how far inside the bank limits the seed is moved before
  /// the first iteration [relative]. Small keeps the start close to the seed's extreme rolls.
  double bound_push = 1e-4;
  /// Ipopt's mu_strategy: "adaptive" or "monotone" (Fiacco-McCormick, starting at
  /// initial_barrier). Ipopt 3.11.9 itself picks adaptive when the Hessian is limited-memory;
  /// neither wins everywhere (docs/refinement.md, "Speed").
  std::string barrier_strategy = "adaptive";
  double initial_barrier = 1e-3;  ///< Ipopt's mu_init (read by the monotone strategy only).
  /// Stall rule: a solve ends after this many Ipopt iterations in a row that improved neither the
  /// best plan by the exact rollout (the refinement keeps it, keep_best_iterate) nor, by 0.1%,
  /// the smooth surrogate's objective at a feasible iterate; 0: off, only max_iterations ends a
  /// solve. Counted in iterations, so runs stay reproducible on any machine. 8 cuts the CPU time
  /// per refinement about 3.5 times at a cost in gain, and misses plans that need many
  /// iterations across a plateau (docs/refinement.md, "Speed"), so it is off by default.
  int stall_iterations = 6;
  /// Ipopt's mumps_mem_percent: MUMPS's extra workspace [%]. Ipopt's default (1000) allocates
  /// ten times what these small systems need; 100 cut the CPU time per solve by a quarter.
  int mumps_memory_percent = 100;
  /// Return the iterate with the best true objective (exact visibility, all hard constraints,
  /// GeolocationPrediction::rollout) among all points Ipopt evaluated, rather than only Ipopt's
  /// last point. The smooth surrogate's optimum is not always the true one's.
  bool keep_best_iterate = true;
  /// Further solves after the first, each with this field-of-view softness [rad] and started
  /// from the best true plan so far (continuation from a soft to a sharper surrogate).
  std::vector<double> continuation_softness{0.03};
  /// No solve for an NLP with more Jacobian entries than this: a bound on the cost that does not
  /// depend on the machine. A 6-UAV plan of 40 steps near 30 zones has 5e5 (a solve then took
  /// 10-16 s and found nothing better); the paper's two UAVs at 40 steps 2.9e4.
  double max_jacobian_entries = 1e5;
  /// Expected wall time [s] of Ipopt's set-up of a solve (its first factorisation, which cannot
  /// be interrupted) per Jacobian entry, before the refiner has measured it: a solve starts
  /// only if the deadline leaves that much. The refiner raises it to the largest rate it
  /// measures on NLPs of 1e4 entries or more. 2e-5 s is the largest measured on the 2-core
  /// build machine under load (docs/refinement.md).
  double setup_seconds_per_jacobian_entry = 2e-5;

  /// Empty if valid, else the first bad field and why.
  std::string validate() const;
};

/// Continuous refinement of an EETS plan with Ipopt (Section 3.3.2; the paper's SQP): maximise
/// the epigraph variable s of the smallest eigenvalue of every target's predicted information
/// over the rolls of every UAV at every step of the seed, under the bank, roll-rate, area and
/// no-go-zone constraints (GeolocationRefinementNlp gives the exact formulation). Exact
/// gradients come from AutoDiff; the Hessian from Ipopt's limited-memory quasi-Newton update.
/// A first solve with a soft field-of-view weight (nlp.field_of_view_softness) is followed by
/// one solve per continuation_softness value, each started from the best true plan so far and
/// all within the same deadline.
///
/// Only Measure::kMinEigenvalue on information is refined; any other objective returns no
/// controls, status kUnsupported and solver_status "unsupported objective". No solve is run
/// either (kSkipped) when no plan of the seed's horizon can beat the seed (noPlanCanExceed: a
/// target that bounds the objective is out of every UAV's reach), or when the NLP has more than
/// max_jacobian_entries Jacobian entries (a bound on the cost). The outcome carries controls
/// only if they pass the exact rollout, end in a viable state (GeolocationPrediction::viable, the
/// recursive feasibility the EETS demands of its leaves) and have a true objective strictly above
/// the seed's, so a caller that accepts "at least as good" never swaps an equal plan.
/// solver_status is the last solve's Ipopt status, with " (no improvement on the seed)" appended
/// when no controls are returned.
///
/// Deadline: every phase ends by the deadline, keeping twice the measured cost of judging the
/// seed in hand for the caller's own check of the result: the wait
/// for the Ipopt lock, the NLP's set-up (GeolocationRefinementNlp::create), each evaluation (the
/// first call that finds the deadline passed ends the solve at once) and Ipopt's work between
/// calls (a solve starts only if its set-up is expected to end in time, and stops when the time
/// left is below twice the longest such stretch measured). Then
/// status kDeadline, with the best plan found before it, if any. Ipopt 3.11 is not thread-safe:
/// every solve in the process is serialised by one mutex. Never reads ./ipopt.opt and never
/// prints.
class IpoptGeolocationRefiner final : public GeolocationRefiner {
 public:
  IpoptGeolocationRefiner();
  /// Throws InvalidArgument naming the bad field if `options` is invalid.
  explicit IpoptGeolocationRefiner(const IpoptRefinerOptions& options);

  const IpoptRefinerOptions& options() const { return options_; }

  RefinementOutcome refine(const GeolocationPrediction& problem, const Plan<double>& seed,
                           const Deadline& deadline) override;

 private:
  IpoptRefinerOptions options_;
  /// What Ipopt's set-up costs per Jacobian entry [s], as measured so far (guarded by the Ipopt
  /// lock).
  double setup_seconds_per_entry_;
};

}  // namespace igmpc
