// SPDX-License-Identifier: Apache-2.0
// Not a test: what Ipopt 3.11.9 does when a TNLP callback asks it to stop, the measurement behind
// the refiner's choice (docs/refinement.md, "Deadline"). A chained Rosenbrock problem of n
// variables with n - 1 inequalities is solved until the `trip`-th evaluation call; from then on
// one kind of callback asks to stop, and the tool prints Ipopt's status, the calls made after
// the trip and how long Ipopt took to return from the first of them.
//
//   igmpc_ipopt_stop_measure [n] [trip]    (defaults 3000 and 31)
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

using Ipopt::Index;
using Ipopt::Number;
using Clock = std::chrono::steady_clock;

struct Stop {};

/// How the solve is asked to stop once tripped.
enum class Mode { kCallback, kFalseF, kFalseG, kFalseGradient, kFalseJacobian, kFalseAll, kThrow };

const char* modeName(Mode mode) {
  switch (mode) {
    case Mode::kCallback:
      return "intermediate_callback returns false";
    case Mode::kFalseF:
      return "eval_f returns false";
    case Mode::kFalseG:
      return "eval_g returns false";
    case Mode::kFalseGradient:
      return "eval_grad_f returns false";
    case Mode::kFalseJacobian:
      return "eval_jac_g returns false";
    case Mode::kFalseAll:
      return "every eval_* returns false";
    case Mode::kThrow:
      return "every eval_* throws";
  }
  return "?";
}

class Rosenbrock final : public Ipopt::TNLP {
 public:
  Rosenbrock(int n, int trip, Mode mode) : n_(n), trip_(trip), mode_(mode) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = n_;
    m = n_ - 1;
    nnz_jac = 2 * (n_ - 1);
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) x_l[i] = -2.0, x_u[i] = 2.0;
    for (Index i = 0; i < m; ++i) g_l[i] = -1.0, g_u[i] = 1.0;
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    for (Index i = 0; i < n; ++i) x[i] = -1.2;
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    if (!call(Mode::kFalseF)) return false;
    f = 0.0;
    for (Index i = 0; i + 1 < n; ++i) {
      f += 100.0 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1.0 - x[i], 2);
    }
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    if (!call(Mode::kFalseGradient)) return false;
    for (Index i = 0; i < n; ++i) g[i] = 0.0;
    for (Index i = 0; i + 1 < n; ++i) {
      const double r = x[i + 1] - x[i] * x[i];
      g[i] += -400.0 * x[i] * r - 2.0 * (1.0 - x[i]);
      g[i + 1] += 200.0 * r;
    }
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    if (!call(Mode::kFalseG)) return false;
    for (Index i = 0; i < m; ++i) g[i] = x[i] * x[i + 1];
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index m, Index, Index* row, Index* column,
                  Number* values) override {
    if (values == nullptr) {
      for (Index i = 0; i < m; ++i) {
        row[2 * i] = row[2 * i + 1] = i;
        column[2 * i] = i;
        column[2 * i + 1] = i + 1;
      }
      return true;
    }
    if (!call(Mode::kFalseJacobian)) return false;
    for (Index i = 0; i < m; ++i) values[2 * i] = x[i + 1], values[2 * i + 1] = x[i];
    return true;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number,
                             Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    if (mode_ != Mode::kCallback || calls_ < trip_) return true;
    noteLateCall();
    return false;
  }
  void finalize_solution(Ipopt::SolverReturn, Index, const Number*, const Number*, const Number*,
                         Index, const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {}

  int lateCalls() const { return late_calls_; }
  Clock::time_point firstLateCall() const { return first_late_; }

 private:
  /// Counts the call; false (or a throw) if it is one that must ask to stop.
  bool call(Mode kind) {
    const bool late = calls_++ >= trip_;
    if (!late) return true;
    noteLateCall();
    if (mode_ == Mode::kThrow) throw Stop{};
    return !(mode_ == kind || mode_ == Mode::kFalseAll);
  }
  void noteLateCall() {
    if (late_calls_++ == 0) first_late_ = Clock::now();
  }

  int n_, trip_;
  Mode mode_;
  int calls_ = 0;
  int late_calls_ = 0;
  Clock::time_point first_late_;
};

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 3000;
  const int trip = argc > 2 ? std::atoi(argv[2]) : 31;
  std::printf("n = %d, asked to stop from evaluation call %d on\n", n, trip);
  for (Mode mode : {Mode::kCallback, Mode::kFalseF, Mode::kFalseG, Mode::kFalseGradient,
                    Mode::kFalseJacobian, Mode::kFalseAll, Mode::kThrow}) {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> application = IpoptApplicationFactory();
    application->Options()->SetStringValue("option_file_name", "");
    application->Options()->SetIntegerValue("print_level", 0);
    application->Options()->SetStringValue("sb", "yes");
    application->Options()->SetStringValue("hessian_approximation", "limited-memory");
    application->Initialize("");
    Rosenbrock* problem = new Rosenbrock(n, trip, mode);
    const Ipopt::SmartPtr<Ipopt::TNLP> tnlp(problem);
    const Ipopt::ApplicationReturnStatus status = application->OptimizeTNLP(tnlp);
    const double after =
        std::chrono::duration<double, std::milli>(Clock::now() - problem->firstLateCall()).count();
    std::printf("%-38s status %4d, calls after the trip %3d, returned %7.2f ms after the first\n",
                modeName(mode), static_cast<int>(status), problem->lateCalls(), after);
  }
  return 0;
}
