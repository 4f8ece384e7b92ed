#include "dipte/interrupt.hpp"

#include <string>

namespace dipte {
namespace {
thread_local InterruptScope* innermost = nullptr;
}

InterruptScope::InterruptScope(std::function<bool()> keep_going, double interval_s)
    : keep_going_(std::move(keep_going)),
      interval_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(interval_s))),
      last_(std::chrono::steady_clock::now()),
      outer_(innermost) {
  innermost = this;
}

InterruptScope::~InterruptScope() { innermost = outer_; }

void check_interrupt(const char* what) {
  InterruptScope* scope = innermost;
  if (!scope || !scope->keep_going_) return;
  if (!scope->stopped_) {
    const auto now = std::chrono::steady_clock::now();
    if (now - scope->last_ < scope->interval_) return;
    scope->last_ = now;
    scope->stopped_ = !scope->keep_going_();
  }
  if (scope->stopped_) throw Cancelled(std::string(what) + " interrupted");
}

}  // namespace dipte
