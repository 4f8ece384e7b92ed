#include "dipte/interrupt.hpp"

#include <atomic>
#include <csignal>
#include <string>

namespace dipte {
namespace {
thread_local InterruptScope* innermost = nullptr;
// The test hook (test_hook::signal_at_check): checks left before the signal (0: off), the checks
// counted since it was armed, and the signal. Off, a check costs one relaxed load more.
std::atomic<long> countdown{0};
std::atomic<long> counted{0};
std::atomic<int> hook_signal{0};

// Whether this check is the hook's n-th (then the signal has been raised).
bool hook_fires() {
  if (countdown.load(std::memory_order_relaxed) == 0) return false;
  counted.fetch_add(1, std::memory_order_relaxed);
  long left = countdown.load(std::memory_order_relaxed);
  while (left > 0 && !countdown.compare_exchange_weak(left, left - 1, std::memory_order_relaxed)) {
  }
  if (left != 1) return false;
  std::raise(hook_signal.load());
  return true;
}
}  // namespace

namespace test_hook {
long signal_at_check(long n, int signum) {
  countdown.store(0);
  const long before = counted.exchange(0);
  hook_signal.store(signum);
  countdown.store(n > 0 ? n : 0);
  return before;
}
}  // namespace test_hook

InterruptScope::InterruptScope(std::function<bool()> keep_going, double interval_s)
    : keep_going_(std::move(keep_going)),
      interval_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(interval_s))),
      last_(std::chrono::steady_clock::now()),
      outer_(innermost) {
  innermost = this;
}

InterruptScope::~InterruptScope() { innermost = outer_; }

void check_interrupt(const char* what) {
  const bool signalled = hook_fires();
  InterruptScope* scope = innermost;
  if (!scope || !scope->keep_going_) return;
  if (!scope->stopped_) {
    const auto now = std::chrono::steady_clock::now();
    if (!signalled && now - scope->last_ < scope->interval_) return;
    scope->last_ = now;
    scope->stopped_ = !scope->keep_going_();
  }
  if (scope->stopped_) throw Cancelled(std::string(what) + " interrupted");
}

}  // namespace dipte
