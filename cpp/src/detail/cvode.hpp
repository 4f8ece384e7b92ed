#pragma once
// RAII wrapper over one CVODE integrator: context, vector, memory and (non)linear
// solvers. Every return flag is checked and turned into a SolverError naming the flag,
// the time reached and CVODE's own message. One instance per thread; no global state.
// SUNDIALS 6 / 7 differences live here and nowhere else.
#include <exception>
#include <string>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "dipte/integrator.hpp"

namespace dipte::detail {

class Cvode {
 public:
  /// ydot = f(t, y); the callback may throw: the exception is rethrown by advance().
  using Rhs = void (*)(double t, const double* y, double* ydot, void* user);

  Cvode(int n, const IntegratorOptions& options, Rhs rhs, void* user);
  ~Cvode();
  Cvode(const Cvode&) = delete;
  Cvode& operator=(const Cvode&) = delete;

  /// Starts (or restarts) at t0 with state y0 (n values).
  void reset(double t0, const double* y0);
  /// Integrates to tout (CVODE interpolates to it exactly) and writes the state into y.
  void advance(double tout, double* y);
  /// Counters since construction.
  IntegratorStats stats() const;

 private:
  static int rhs_trampoline(sunrealtype t, N_Vector y, N_Vector ydot, void* self);
  static void error_handler(int code, const char* module, const char* function, char* msg,
                            void* self);
  void check(int flag, const char* call);
  void release();

  int n_;
  IntegratorOptions options_;
  Rhs rhs_;
  void* user_;
  SUNContext context_ = nullptr;
  N_Vector y_ = nullptr;
  void* memory_ = nullptr;
  SUNMatrix matrix_ = nullptr;
  SUNLinearSolver linear_solver_ = nullptr;
  SUNNonlinearSolver nonlinear_solver_ = nullptr;
  double t_ = 0;
  std::string last_message_;
  std::exception_ptr rhs_error_;
  unsigned calls_ = 0;  // right-hand side evaluations, for check_interrupt every 256
};

}  // namespace dipte::detail
