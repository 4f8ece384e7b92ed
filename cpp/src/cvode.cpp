#include "detail/cvode.hpp"

#include <cmath>
#include <cstdlib>

#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"

namespace dipte {

DIPTE_CHOICE_TABLE(Method, method_choices, "method", "integration method",
                   {Method::adams, "adams", "Adams-Moulton with fixed-point iteration (non-stiff)"},
                   {Method::bdf, "bdf", "BDF with Newton iteration (stiff)"})

Method parse_method(const std::string& name) { return method_choices().parse(name); }

std::string to_string(Method method) { return method_choices().name(method); }

void validate(const IntegratorOptions& o) {
  require_positive(o.rtol, "relative tolerance rtol");
  require_positive(o.atol, "absolute tolerance atol");
  if (o.max_steps <= 0) {
    throw InputError("max_steps must be > 0, got " + std::to_string(o.max_steps));
  }
}

namespace detail {

Cvode::Cvode(int n, const IntegratorOptions& options, Rhs rhs, void* user)
    : n_(n), options_(options), rhs_(rhs), user_(user) {
  validate(options_);
  // Construction failures release what was made so far (the destructor runs on none).
  try {
#if SUNDIALS_VERSION_MAJOR >= 7
    check(SUNContext_Create(SUN_COMM_NULL, &context_), "SUNContext_Create");
#else
    check(SUNContext_Create(nullptr, &context_), "SUNContext_Create");
#endif
    y_ = N_VNew_Serial(n_, context_);
    if (!y_) throw SolverError("CVODE: N_VNew_Serial failed (out of memory?)");
    N_VConst(0.0, y_);
    memory_ = CVodeCreate(options_.method == Method::adams ? CV_ADAMS : CV_BDF, context_);
    if (!memory_) throw SolverError("CVODE: CVodeCreate failed (out of memory?)");
#if SUNDIALS_VERSION_MAJOR < 7
    check(CVodeSetErrHandlerFn(memory_, &Cvode::error_handler, this), "CVodeSetErrHandlerFn");
#endif
    check(CVodeInit(memory_, &Cvode::rhs_trampoline, 0.0, y_), "CVodeInit");
    check(CVodeSetUserData(memory_, this), "CVodeSetUserData");
    check(CVodeSStolerances(memory_, options_.rtol, options_.atol), "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(memory_, options_.max_steps), "CVodeSetMaxNumSteps");
    if (options_.method == Method::adams) {
      nonlinear_solver_ = SUNNonlinSol_FixedPoint(y_, 0, context_);
      if (!nonlinear_solver_) throw SolverError("CVODE: SUNNonlinSol_FixedPoint failed");
      check(CVodeSetNonlinearSolver(memory_, nonlinear_solver_), "CVodeSetNonlinearSolver");
    } else {
      matrix_ = SUNDenseMatrix(n_, n_, context_);
      linear_solver_ = SUNLinSol_Dense(y_, matrix_, context_);
      if (!matrix_ || !linear_solver_) throw SolverError("CVODE: dense linear solver creation failed");
      check(CVodeSetLinearSolver(memory_, linear_solver_, matrix_), "CVodeSetLinearSolver");
    }
  } catch (...) {
    release();
    throw;
  }
}

Cvode::~Cvode() { release(); }

void Cvode::release() {
  if (memory_) CVodeFree(&memory_);
  if (nonlinear_solver_) SUNNonlinSolFree(nonlinear_solver_);
  if (linear_solver_) SUNLinSolFree(linear_solver_);
  if (matrix_) SUNMatDestroy(matrix_);
  if (y_) N_VDestroy(y_);
  if (context_) SUNContext_Free(&context_);
  memory_ = nullptr, nonlinear_solver_ = nullptr, linear_solver_ = nullptr;
  matrix_ = nullptr, y_ = nullptr, context_ = nullptr;
}

int Cvode::rhs_trampoline(sunrealtype t, N_Vector y, N_Vector ydot, void* self) {
  auto* c = static_cast<Cvode*>(self);
  // Once failed, always failed: CVODE's fixed-point solver takes a failed evaluation for a
  // convergence failure and retries with a smaller step, which must not succeed.
  if (c->rhs_error_) return -1;
  try {
    // A few microseconds of work between checks: a signal stops a long history promptly.
    if ((++c->calls_ & 255u) == 0) check_interrupt("integration");
    c->rhs_(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), c->user_);
    for (int i = 0; i < c->n_; ++i) {
      if (!std::isfinite(N_VGetArrayPointer(ydot)[i])) {
        throw SolverError("CVODE: the right-hand side is not finite at t = " +
                          format_value(t) + " s");
      }
    }
    return 0;
  } catch (...) {
    c->rhs_error_ = std::current_exception();
    return -1;  // unrecoverable (CVode returns CV_RHSFUNC_FAIL or, in the fixed-point solver, fails to converge)
  }
}

void Cvode::error_handler(int, const char* module, const char* function, char* msg, void* self) {
  static_cast<Cvode*>(self)->last_message_ =
      std::string(module ? module : "CVODE") + "." + (function ? function : "?") + ": " +
      (msg ? msg : "");
}

void Cvode::check(int flag, const char* call) {
  if (flag >= 0) return;
  if (rhs_error_) {
    std::exception_ptr e = rhs_error_;
    rhs_error_ = nullptr;
    std::rethrow_exception(e);
  }
  char* name = memory_ ? CVodeGetReturnFlagName(flag) : nullptr;
  std::string message = std::string("CVODE ") + call + " failed with " +
                        (name ? name : std::to_string(flag)) + " at t = " + format_value(t_) + " s";
  std::free(name);
  if (flag == CV_TOO_MUCH_WORK) {
    message += " (the step budget max_steps = " + std::to_string(options_.max_steps) +
               " ran out: raise max_steps or loosen rtol)";
  } else if (flag == CV_TOO_MUCH_ACC) {
    message += " (rtol/atol below what double precision can deliver: loosen them)";
  }
  if (!last_message_.empty()) message += "; " + last_message_;
  throw SolverError(message);
}

void Cvode::reset(double t0, const double* y0) {
  double* data = N_VGetArrayPointer(y_);
  for (int i = 0; i < n_; ++i) data[i] = y0[i];
  t_ = t0;
  check(CVodeReInit(memory_, t0, y_), "CVodeReInit");
}

void Cvode::advance(double tout, double* y) {
  if (tout != t_) {
    double reached = t_;
    const int flag = CVode(memory_, tout, y_, &reached, CV_NORMAL);
    t_ = reached;
    check(rhs_error_ ? -1 : flag, "CVode");
  }
  const double* data = N_VGetArrayPointer(y_);
  for (int i = 0; i < n_; ++i) y[i] = data[i];
}

IntegratorStats Cvode::stats() const {
  IntegratorStats s;
  CVodeGetNumSteps(memory_, &s.steps);
  CVodeGetNumRhsEvals(memory_, &s.rhs_evaluations);
  CVodeGetNumErrTestFails(memory_, &s.error_test_failures);
  CVodeGetNumNonlinSolvIters(memory_, &s.nonlinear_iterations);
  CVodeGetNumNonlinSolvConvFails(memory_, &s.nonlinear_convergence_failures);
  return s;
}

}  // namespace detail
}  // namespace dipte
