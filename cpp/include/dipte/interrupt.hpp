#pragma once
/// The one interruption point of every long loop: charts on every path, fits, pitch
/// histories, Floquet integrations, aerodynamic curves. A loop calls check_interrupt()
/// between pieces of work of at most a few milliseconds; a front end (the Python bindings,
/// dipte_sweep) says what stops the work (Ctrl-C, SIGTERM) with an InterruptScope around
/// the call, on the calling thread. Work that is stopped throws Cancelled and leaves
/// nothing behind: every output is written only after the computation returns.
#include <chrono>
#include <cstddef>
#include <functional>

#include "dipte/errors.hpp"

namespace dipte {

/// Progress of a long computation, called on the calling thread with the work done and the
/// total (cells, points, least-squares solves); returning false cancels it (it then throws
/// Cancelled).
using Progress = std::function<bool(std::size_t done, std::size_t total)>;

/// Thrown when a computation is stopped: by an InterruptScope's check or by a progress
/// callback that returned false.
class Cancelled : public Error {
 public:
  using Error::Error;
};

/// While alive, check_interrupt() on this thread asks `keep_going` (at most every
/// `interval_s` seconds) and throws Cancelled when it returns false, and at every check
/// after that without asking again (a Python signal handler's exception stays pending). Scopes nest (the
/// innermost one is asked); other threads are not affected: the OpenMP loops check on their
/// calling thread and stop their workers themselves.
class InterruptScope {
 public:
  explicit InterruptScope(std::function<bool()> keep_going, double interval_s = 0.02);
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  friend void check_interrupt(const char* what);
  std::function<bool()> keep_going_;
  std::chrono::steady_clock::duration interval_;
  std::chrono::steady_clock::time_point last_;
  InterruptScope* outer_;
  bool stopped_ = false;
};

/// Throws Cancelled("<what> interrupted") if the innermost scope of this thread says stop;
/// costs a clock read otherwise, and nothing on a thread without a scope.
void check_interrupt(const char* what);

namespace test_hook {
/// For tests: a signal delivered at a chosen check instead of at a wall-clock time. From now
/// on check_interrupt() counts its calls on every thread, and the n-th one (n >= 1) raises
/// `signum` (std::raise, as if it had arrived then) and asks the calling thread's scope at once,
/// whatever its interval. Returns the calls counted since the previous call of this function;
/// n = 0 disarms (and counts nothing further). n larger than any run only counts the checks.
long signal_at_check(long n, int signum);
}  // namespace test_hook

}  // namespace dipte
